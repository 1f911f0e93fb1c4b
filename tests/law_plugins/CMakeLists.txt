# Contact laws that only the tests use, each NAME.so in MILLSIM_LAW_TEST_PLUGIN_DIR (apart
# from the real plugin path, so that the per-law suites and `millsim plugins` never see them).
set(MILLSIM_LAW_TEST_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/plugins PARENT_SCOPE)

set(laws walton_braun_stiffnesses counting_law restitution_floor)
foreach(law IN LISTS laws)
  add_library(${law} MODULE ${law}.cpp)
  target_link_libraries(${law} PRIVATE millsim::plugin_api millsim_warnings)
  set_target_properties(${law} PROPERTIES
    PREFIX ""
    CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plugins)
endforeach()
target_include_directories(walton_braun_stiffnesses PRIVATE ${PROJECT_SOURCE_DIR}/plugins/walton_braun)
set(MILLSIM_LAW_TEST_PLUGIN_TARGETS ${laws} PARENT_SCOPE)
