# The plugin API: headers only, all a plugin needs.
add_library(millsim_plugin_api INTERFACE)
add_library(millsim::plugin_api ALIAS millsim_plugin_api)
target_include_directories(millsim_plugin_api INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_compile_features(millsim_plugin_api INTERFACE cxx_std_20)
set_target_properties(millsim_plugin_api PROPERTIES EXPORT_NAME plugin_api)
install(TARGETS millsim_plugin_api EXPORT millsimTargets)
install(DIRECTORY include/millsim DESTINATION include)

file(READ ${PROJECT_SOURCE_DIR}/examples/scenes/standard.toml MILLSIM_STANDARD_SCENE)
configure_file(src/scene/standard_scene.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/standard_scene.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${PROJECT_SOURCE_DIR}/examples/scenes/standard.toml)

# The engine and everything around it, as a library the CLI, tests and benchmarks share.
add_library(millsim_core STATIC
  src/plugins/plugin_registry.cpp
  src/plugins/contact_model.cpp
  src/core/liner.cpp
  src/core/outline_check.cpp
  src/core/cell_grid.cpp
  src/core/engine.cpp
  src/core/charge.cpp
  src/core/batch_means.cpp
  src/core/mill_run.cpp
  src/scene/scene_error.cpp
  src/scene/table_reader.cpp
  src/scene/liner_profile.cpp
  src/scene/scene_reader.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/standard_scene.cpp
  src/scene/mill_setup.cpp
  src/output/atomic_file.cpp
  src/output/power_figures.cpp
  src/output/power_csv.cpp
  src/output/summary.cpp
  src/run/simulation.cpp
  src/run/checkpoint.cpp
)
target_include_directories(millsim_core PUBLIC src)
target_compile_definitions(millsim_core PRIVATE MILLSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(millsim_core
  PUBLIC millsim::plugin_api Eigen3::Eigen tomlplusplus::tomlplusplus fmt::fmt
  PRIVATE Boost::filesystem Boost::headers ${CMAKE_DL_LIBS} millsim_warnings)

# Pictures of the mill (Cairo), apart from the engine so that it never depends on them.
add_library(millsim_render STATIC
  src/render/colour_scale.cpp
  src/render/picture_annotations.cpp
  src/render/mill_picture.cpp
  src/render/scene_view.cpp
  src/render/snapshot_writer.cpp
)
target_link_libraries(millsim_render PUBLIC millsim_core PkgConfig::CAIRO PRIVATE millsim_warnings)

# The command-line program.
add_executable(millsim
  src/cli/main.cpp
  src/cli/progress.cpp
  src/cli/run_command.cpp
  src/cli/stop_signal.cpp
  src/cli/check_command.cpp
  src/cli/plugins_command.cpp
  src/cli/render_command.cpp
)
target_link_libraries(millsim PRIVATE millsim_core millsim_render CLI11::CLI11 millsim_warnings)
add_dependencies(millsim linear_spring_dashpot hertz_mindlin rectangular_lifters
                 trapezoidal_lifters triangular_lifters semicircular_lifters)
install(TARGETS millsim RUNTIME DESTINATION bin)
