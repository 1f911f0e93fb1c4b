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

# millsim_room(FOLDER SOURCES... [ROOMS rooms...] [PUBLIC libs...] [PRIVATE libs...]): the
# static library millsim_FOLDER of the sources in src/FOLDER (docs/architecture.md lists the
# rooms and the arrows between them). Its headers are seen as "FOLDER/x.hpp" through a view
# holding that folder alone, so a room sees the headers of the rooms it links and of no other;
# ROOMS are the rooms it may use.
function(millsim_room folder)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;ROOMS;PUBLIC;PRIVATE")
  set(target millsim_${folder})
  add_library(${target} STATIC ${arg_SOURCES})
  set(view ${CMAKE_CURRENT_BINARY_DIR}/rooms/${folder})
  file(MAKE_DIRECTORY ${view})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/src/${folder} ${view}/${folder} SYMBOLIC)
  target_include_directories(${target} PUBLIC ${view})
  set_property(GLOBAL APPEND PROPERTY MILLSIM_ROOMS ${folder})
  list(TRANSFORM arg_ROOMS PREPEND millsim_)
  target_link_libraries(${target} PUBLIC ${arg_ROOMS} ${arg_PUBLIC}
                        PRIVATE ${arg_PRIVATE} millsim_warnings)
endfunction()

# The plugin host: finds, checks and loads contact laws and liner geometries.
millsim_room(plugins
  SOURCES src/plugins/plugin_registry.cpp src/plugins/elf_symbols.cpp src/plugins/contact_model.cpp
          src/plugins/geometry_outline.cpp src/plugins/in_process_law.cpp
          src/plugins/material_combine.cpp
  PUBLIC millsim::plugin_api
  PRIVATE Boost::filesystem Boost::headers ${CMAKE_DL_LIBS})

# Statistics of a series: overlapping batch means and their interval.
millsim_room(stats SOURCES src/stats/batch_means.cpp src/stats/mser.cpp PRIVATE Boost::headers)

# Files written so that a reader never sees half of one; numbers as text that reads back exactly.
millsim_room(io SOURCES src/io/atomic_file.cpp src/io/number_text.cpp PRIVATE fmt::fmt)

# The engine: balls, liner, contact detection, forces, integration, the energy ledger.
millsim_room(core
  SOURCES src/core/outline.cpp src/core/liner.cpp src/core/outline_check.cpp src/core/cell_grid.cpp
          src/core/engine.cpp src/core/instability.cpp src/core/charge.cpp src/core/run_schedule.cpp
          src/core/energy_watch.cpp src/core/pair_models.cpp
  ROOMS plugins stats
  PUBLIC Eigen3::Eigen)

# The 3D engine: spheres in a slab periodic along the axis, in the extruded liner.
millsim_room(core3d
  SOURCES src/core3d/periodic_grid.cpp src/core3d/engine_3d.cpp src/core3d/charge_3d.cpp
          src/core3d/energy_watch_3d.cpp src/core3d/engine_3d_checkpoint.cpp
          src/core3d/engine_3d_end_walls.cpp
          src/core3d/engine_3d_renumber.cpp
  ROOMS core plugins
  PUBLIC Eigen3::Eigen)

# Scene files (TOML) to validated plain structs.
millsim_room(scene
  SOURCES src/scene/scene_error.cpp src/scene/resource_limits.cpp src/scene/input_file.cpp
          src/scene/table_reader.cpp src/scene/liner_profile.cpp src/scene/scene_materials.cpp
          src/scene/material_pairs.cpp
          src/scene/scene_reader.cpp src/scene/scene_include.cpp ${CMAKE_CURRENT_BINARY_DIR}/standard_scene.cpp
  ROOMS core plugins
  PUBLIC tomlplusplus::tomlplusplus
  PRIVATE fmt::fmt)

# Single-contact references and the calibration of law parameters; the power fit.
millsim_room(calibrate
  SOURCES src/calibrate/power_fit.cpp src/calibrate/single_contact.cpp
          src/calibrate/runge_kutta_impact.cpp src/calibrate/reference_impact.cpp
          src/calibrate/explicit_impact.cpp src/calibrate/restitution_calibration.cpp
          src/calibrate/scene_restitution.cpp src/calibrate/stiffness_calibration.cpp
          src/calibrate/contact_convergence.cpp src/calibrate/single_contact_3d.cpp
          $<$<BOOL:${MILLSIM_WITH_SUNDIALS}>:src/calibrate/cvode_impact.cpp>
  ROOMS scene core plugins
  PUBLIC tomlplusplus::tomlplusplus
  PRIVATE fmt::fmt Boost::headers)
if(MILLSIM_WITH_SUNDIALS)
  target_compile_definitions(millsim_calibrate PUBLIC MILLSIM_HAVE_SUNDIALS)
  target_link_libraries(millsim_calibrate PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial)
endif()

# Conformance suites of contact law and geometry plugins (`millsim plugin test`, the tests).
millsim_room(conformance
  SOURCES src/conformance/law_conformance.cpp src/conformance/law_conformance_3d.cpp
          src/conformance/geometry_conformance.cpp
  ROOMS calibrate core plugins
  PRIVATE fmt::fmt)

# Mill set-up: a scene and the plugins it names to a ready engine.
millsim_room(setup SOURCES src/setup/mill_setup.cpp ROOMS calibrate scene core3d core plugins
             PRIVATE fmt::fmt)

# Empirical power formulas (Bond, torque arm) for a scene; no-load and gross power.
millsim_room(formulas
  SOURCES src/formulas/empirical_power.cpp src/formulas/scene_formulas.cpp
          src/formulas/gross_power.cpp
  ROOMS scene
  PUBLIC tomlplusplus::tomlplusplus
  PRIVATE fmt::fmt)

# Pictures (Cairo): the mill, line plots, colour scales, the observers' results.
millsim_room(draw
  SOURCES src/draw/colour_scale.cpp src/draw/picture_annotations.cpp src/draw/mill_picture.cpp
          src/draw/scene_view.cpp src/draw/snapshot_writer.cpp src/draw/line_plot.cpp
          src/draw/canvas.cpp src/draw/observer_pictures.cpp
  ROOMS observe setup scene core3d core
  PUBLIC PkgConfig::CAIRO
  PRIVATE fmt::fmt)

# Observers of the engine's steps: impact spectra, wear map, charge profile, VTK.
millsim_room(observe
  SOURCES src/observe/impact_spectra.cpp src/observe/liner_period.cpp src/observe/wear_map.cpp
          src/observe/charge_profile.cpp src/observe/morrell_angles.cpp
          src/observe/vtk_series.cpp src/observe/observe_files.cpp src/observe/end_wall_wear.cpp
  ROOMS io core3d core
  PRIVATE fmt::fmt)

# What a run writes: power.csv, summary.json, the observers' files.
millsim_room(output
  SOURCES src/output/power_figures.cpp src/output/power_csv.cpp src/output/summary.cpp
          src/output/observer_set.cpp src/output/output_lock.cpp
  ROOMS draw observe setup formulas scene core3d core stats io
  PUBLIC tomlplusplus::tomlplusplus
  PRIVATE fmt::fmt)

# The run protocol: a scene to its power figures, checkpoints, convergence runs.
millsim_room(run
  SOURCES src/run/mill_run.cpp src/run/mill_run_3d.cpp src/run/simulation.cpp
          src/run/slab_simulation.cpp src/run/convergence.cpp src/run/checkpoint.cpp
          src/run/run_directory.cpp src/run/settled_bed.cpp
  ROOMS output setup scene core3d core
  PRIVATE fmt::fmt)
target_compile_definitions(millsim_run PRIVATE MILLSIM_VERSION="${PROJECT_VERSION}")

# Studies: sweeps over scene keys on threads and, when built with it, MPI ranks.
find_package(MPI COMPONENTS CXX QUIET)
option(MILLSIM_WITH_MPI "Spread sweeps over MPI ranks (needs OpenMPI)" ${MPI_CXX_FOUND})
if(MILLSIM_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "MILLSIM_WITH_MPI is ON but no MPI was found (Debian: libopenmpi-dev)")
endif()
millsim_room(study
  SOURCES src/study/toml_text.cpp src/study/study_spec.cpp src/study/study_cases.cpp
          src/study/case_outcome.cpp src/study/results_csv.cpp src/study/axis_series.cpp
          src/study/study_plots.cpp src/study/sweep.cpp src/study/transport.cpp
          $<IF:$<BOOL:${MILLSIM_WITH_MPI}>,src/study/mpi_transport.cpp,src/study/no_mpi_transport.cpp>
  ROOMS run output draw formulas setup scene core stats io
  PUBLIC tomlplusplus::tomlplusplus
  PRIVATE fmt::fmt)
if(MILLSIM_WITH_MPI)
  target_link_libraries(millsim_study PRIVATE MPI::MPI_CXX)
endif()

# Predictions with an uncertainty band: sampled designs of a scene's [uncertain] inputs run
# as studies, quantile bands and sensitivity indices.
millsim_room(uncertainty
  SOURCES src/uncertainty/latin_hypercube.cpp src/uncertainty/sensitivity.cpp
          src/uncertainty/uncertain_inputs.cpp src/uncertainty/prediction_design.cpp
          src/uncertainty/prediction.cpp src/uncertainty/measured_power.cpp
          src/uncertainty/validation_report.cpp src/uncertainty/joint_fit.cpp
          src/uncertainty/joint_fit_report.cpp src/uncertainty/measured_mills.cpp
          src/uncertainty/closure_fit.cpp
  ROOMS study draw
  PUBLIC tomlplusplus::tomlplusplus
  PRIVATE fmt::fmt Boost::headers Eigen3::Eigen)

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
  src/cli/sweep_jobs.cpp
  src/cli/predict_command.cpp
  src/cli/validate_command.cpp
  src/cli/calibrate_mills_command.cpp
  src/cli/calibrate_closure_command.cpp
  src/cli/formulas_command.cpp
  src/cli/time_step_warning.cpp
  src/cli/calibrate_power_command.cpp
  src/cli/convergence_command.cpp
  src/cli/calibrate_contact_command.cpp
  src/cli/material_pair_choice.cpp
  src/cli/plugin_test_command.cpp
)
set(view ${CMAKE_CURRENT_BINARY_DIR}/rooms/cli)
file(MAKE_DIRECTORY ${view})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/src/cli ${view}/cli SYMBOLIC)
target_include_directories(millsim PRIVATE ${view})
target_link_libraries(millsim PRIVATE millsim_uncertainty millsim_study millsim_run millsim_output millsim_observe
                      millsim_draw millsim_formulas millsim_setup millsim_conformance millsim_calibrate millsim_scene
                      millsim_core millsim_plugins millsim_io CLI11::CLI11 fmt::fmt
                      millsim_warnings)
add_dependencies(millsim millsim_plugin_modules)
install(TARGETS millsim RUNTIME DESTINATION bin)

# Each room's direct links, for the architecture.rooms test: "room<TAB>target<TAB>links".
get_property(rooms GLOBAL PROPERTY MILLSIM_ROOMS)
set(room_links "cli\tmillsim\t$<TARGET_PROPERTY:millsim,LINK_LIBRARIES>\n")
foreach(room IN LISTS rooms)
  string(APPEND room_links
         "${room}\tmillsim_${room}\t$<TARGET_PROPERTY:millsim_${room},LINK_LIBRARIES>\n")
endforeach()
file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/room_links.txt CONTENT "${room_links}")

# The Python module (built when pybind11 is found).
add_subdirectory(python)
