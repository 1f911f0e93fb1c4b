# Deliberately broken plugins, each NAME.so in its own directory under
# MILLSIM_BROKEN_PLUGIN_DIR (so that they never sit on the real plugin path). `twin` is built
# twice, into twin_a/ and twin_b/.
set(MILLSIM_BROKEN_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)

function(millsim_broken_plugin target name dir)
  add_library(${target} MODULE ${name}.cpp)
  target_link_libraries(${target} PRIVATE millsim::plugin_api millsim_warnings)
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    OUTPUT_NAME ${name}
    CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${dir})
endfunction()

set(cases wrong_abi_major newer_abi_minor wrong_struct_size no_manifest throwing_prepare
          nan_forces default_outside_bounds misnamed history_overrun energy_creating
          wrong_3d_parity combine_without_material)
set(MILLSIM_BROKEN_PLUGIN_TARGETS broken_twin_a broken_twin_b)
foreach(case IN LISTS cases)
  millsim_broken_plugin(broken_${case} ${case} ${case})
  list(APPEND MILLSIM_BROKEN_PLUGIN_TARGETS broken_${case})
endforeach()
millsim_broken_plugin(broken_twin_a twin twin_a)
millsim_broken_plugin(broken_twin_b twin twin_b)
set(MILLSIM_BROKEN_PLUGIN_TARGETS ${MILLSIM_BROKEN_PLUGIN_TARGETS} PARENT_SCOPE)
