# millsim_add_plugin(NAME SOURCES...): a contact law or geometry plugin NAME.so in the
# directory where the millsim CLI looks for plugins. NAME must equal the name the plugin
# registers (the file stem is its identity).
function(millsim_add_plugin name)
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE millsim::plugin_api millsim_warnings)
  if(MILLSIM_FUZZ)
    # libFuzzer keeps pointers to coverage counters; a plugin is unloaded after each input.
    target_compile_options(${name} PRIVATE -fno-sanitize=fuzzer-no-link)
  endif()
  set_target_properties(${name} PROPERTIES
    PREFIX ""
    CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY ${MILLSIM_PLUGIN_OUTPUT_DIR})
  install(TARGETS ${name} LIBRARY DESTINATION lib/millsim/plugins)
endfunction()
