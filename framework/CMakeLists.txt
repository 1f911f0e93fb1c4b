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

# SUNDIALS CVODE for the single-contact reference solver (millsim calibrate contact); without
# it the solver falls back to an adaptive Runge-Kutta integrator.
find_package(SUNDIALS COMPONENTS cvode QUIET)
option(MILLSIM_WITH_SUNDIALS "Single-contact reference solver with SUNDIALS CVODE" ${SUNDIALS_FOUND})
if(MILLSIM_WITH_SUNDIALS AND NOT SUNDIALS_FOUND)
  message(FATAL_ERROR "MILLSIM_WITH_SUNDIALS is ON but no SUNDIALS was found (Debian: libsundials-dev)")
endif()

# The engine and everything around it, as a library the CLI, tests and benchmarks share.
add_library(millsim_core STATIC
  src/plugins/plugin_registry.cpp
  src/plugins/elf_symbols.cpp
  src/plugins/contact_model.cpp
  src/core/liner.cpp
  src/core/outline_check.cpp
  src/core/cell_grid.cpp
  src/core/engine.cpp
  src/core/charge.cpp
  src/core/batch_means.cpp
  src/core/mill_run.cpp
  src/core/energy_watch.cpp
  src/scene/scene_error.cpp
  src/scene/resource_limits.cpp
  src/scene/input_file.cpp
  src/scene/table_reader.cpp
  src/scene/liner_profile.cpp
  src/scene/scene_reader.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/standard_scene.cpp
  src/scene/mill_setup.cpp
  src/output/atomic_file.cpp
  src/output/output_lock.cpp
  src/output/power_figures.cpp
  src/output/power_csv.cpp
  src/output/summary.cpp
  src/run/simulation.cpp
  src/run/convergence.cpp
  src/run/checkpoint.cpp
  src/formulas/empirical_power.cpp
  src/formulas/scene_formulas.cpp
  src/calibrate/power_fit.cpp
  src/calibrate/single_contact.cpp
  src/calibrate/runge_kutta_impact.cpp
  src/calibrate/reference_impact.cpp
  src/calibrate/explicit_impact.cpp
  src/calibrate/restitution_calibration.cpp
  src/calibrate/scene_restitution.cpp
  src/calibrate/stiffness_calibration.cpp
  src/calibrate/contact_convergence.cpp
  $<$<BOOL:${MILLSIM_WITH_SUNDIALS}>:src/calibrate/cvode_impact.cpp>
)
target_include_directories(millsim_core PUBLIC src)
target_compile_definitions(millsim_core PRIVATE MILLSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(millsim_core
  PUBLIC millsim::plugin_api Eigen3::Eigen tomlplusplus::tomlplusplus fmt::fmt
  PRIVATE Boost::filesystem Boost::headers ${CMAKE_DL_LIBS} millsim_warnings)
if(MILLSIM_WITH_SUNDIALS)
  target_compile_definitions(millsim_core PUBLIC MILLSIM_HAVE_SUNDIALS)
  target_link_libraries(millsim_core PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial)
endif()

# Pictures of the mill (Cairo), apart from the engine so that it never depends on them.
add_library(millsim_render STATIC
  src/render/colour_scale.cpp
  src/render/picture_annotations.cpp
  src/render/mill_picture.cpp
  src/render/scene_view.cpp
  src/render/snapshot_writer.cpp
)
target_link_libraries(millsim_render PUBLIC millsim_core PkgConfig::CAIRO PRIVATE millsim_warnings)

# Plots (Cairo).
add_library(millsim_plot STATIC src/plot/line_plot.cpp)
target_include_directories(millsim_plot PUBLIC src)
target_link_libraries(millsim_plot PUBLIC fmt::fmt PRIVATE PkgConfig::CAIRO millsim_warnings)

# Observers a scene switches on in [output]: impact spectra, wear map, charge profile, VTK.
add_library(millsim_observe STATIC
  src/observe/impact_spectra.cpp
  src/observe/liner_period.cpp
  src/observe/wear_map.cpp
  src/observe/charge_profile.cpp
  src/observe/morrell_angles.cpp
  src/observe/vtk_series.cpp
  src/observe/observe_files.cpp
  src/observe/observer_set.cpp
)
target_link_libraries(millsim_observe PUBLIC millsim_core millsim_render millsim_plot
                      PRIVATE PkgConfig::CAIRO millsim_warnings)

# Studies: sweeps over scene keys on threads and, when built with it, MPI ranks.
find_package(MPI COMPONENTS CXX QUIET)
option(MILLSIM_WITH_MPI "Spread sweeps over MPI ranks (needs OpenMPI)" ${MPI_CXX_FOUND})
if(MILLSIM_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "MILLSIM_WITH_MPI is ON but no MPI was found (Debian: libopenmpi-dev)")
endif()
add_library(millsim_study STATIC
  src/study/toml_text.cpp
  src/study/study_spec.cpp
  src/study/study_cases.cpp
  src/study/case_outcome.cpp
  src/study/results_csv.cpp
  src/study/axis_series.cpp
  src/study/study_plots.cpp
  src/study/sweep.cpp
  src/study/transport.cpp
  $<IF:$<BOOL:${MILLSIM_WITH_MPI}>,src/study/mpi_transport.cpp,src/study/no_mpi_transport.cpp>
)
target_link_libraries(millsim_study PUBLIC millsim_core millsim_plot PRIVATE millsim_warnings
                      $<$<BOOL:${MILLSIM_WITH_MPI}>:MPI::MPI_CXX>)

# The command-line program.
add_executable(millsim
  src/cli/main.cpp
  src/cli/progress.cpp
  src/cli/run_command.cpp
  src/cli/stop_signal.cpp
  src/cli/check_command.cpp
  src/cli/plugins_command.cpp
  src/cli/render_command.cpp
  src/cli/sweep_progress.cpp
  src/cli/sweep_command.cpp
  src/cli/formulas_command.cpp
  src/cli/time_step_warning.cpp
  src/cli/calibrate_power_command.cpp
  src/cli/convergence_command.cpp
  src/cli/calibrate_contact_command.cpp
)
target_link_libraries(millsim PRIVATE millsim_core millsim_render millsim_observe millsim_study CLI11::CLI11
                      millsim_warnings)
add_dependencies(millsim linear_spring_dashpot hertz_mindlin rectangular_lifters
                 trapezoidal_lifters triangular_lifters semicircular_lifters)
install(TARGETS millsim RUNTIME DESTINATION bin)
