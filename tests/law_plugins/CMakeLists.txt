# Contact laws that only the tests use, each NAME.so in MILLSIM_LAW_TEST_PLUGIN_DIR (apart
# from the real plugin path, so that the per-law suites and `millsim plugins` never see them).
set(MILLSIM_LAW_TEST_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/plugins PARENT_SCOPE)

add_library(walton_braun_stiffnesses MODULE walton_braun_stiffnesses.cpp)
target_include_directories(walton_braun_stiffnesses PRIVATE ${PROJECT_SOURCE_DIR}/plugins/walton_braun)
target_link_libraries(walton_braun_stiffnesses PRIVATE millsim::plugin_api millsim_warnings)
set_target_properties(walton_braun_stiffnesses PROPERTIES
  PREFIX ""
  CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins)
set(MILLSIM_LAW_TEST_PLUGIN_TARGETS walton_braun_stiffnesses PARENT_SCOPE)
