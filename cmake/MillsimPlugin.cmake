# millsim_add_plugin(NAME SOURCES...): a contact law or geometry plugin NAME.so. NAME must
# equal the name the plugin registers (the file stem is its identity).
#
# Used in the millsim tree and installed with millsim's CMake package for plugins built out of
# tree (find_package(millsim)). The library lands in MILLSIM_PLUGIN_OUTPUT_DIR, which the
# millsim tree sets to the directory the CLI searches; out of tree it defaults to
# ${CMAKE_BINARY_DIR}/plugins, a directory to name in [plugins] paths or MILLSIM_PLUGIN_PATH.
function(millsim_add_plugin name)
  if(NOT DEFINED MILLSIM_PLUGIN_OUTPUT_DIR)
    set(MILLSIM_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/plugins)
  endif()
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE millsim::plugin_api)
  if(TARGET millsim_warnings)
    target_link_libraries(${name} PRIVATE millsim_warnings)
  endif()
  # Neither flag changes a result; they let the compiler turn the law's branches into selects
  # and vectorise the SDK's batch loop (sqrt need not set errno, and floating-point operations
  # may be computed speculatively).
  target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno>
                                         $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-trapping-math>)
  if(MILLSIM_FUZZ)
    # libFuzzer keeps pointers to coverage counters; a plugin is unloaded after each input.
    target_compile_options(${name} PRIVATE -fno-sanitize=fuzzer-no-link)
  endif()
  set_target_properties(${name} PROPERTIES
    PREFIX ""
    CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY ${MILLSIM_PLUGIN_OUTPUT_DIR})
  install(TARGETS ${name} LIBRARY DESTINATION lib/millsim/plugins)
  if(TARGET millsim_plugin_modules) # in the millsim tree
    add_dependencies(millsim_plugin_modules ${name})
  endif()
endfunction()
