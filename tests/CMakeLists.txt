find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(broken_plugins)
add_subdirectory(law_plugins)

# Physics and geometry of the engine, the built-in contact law and liner geometry; scene
# reading; the mill as a whole; the command line. Plugins are loaded from the directory the
# build writes them to, the CLI is run as built.
add_executable(millsim_tests
  test_linear_law.cpp
  test_contact_laws.cpp
  test_sdk_params.cpp
  test_in_process_law.cpp
  test_contact_laws_3d.cpp
  test_hertz_mindlin.cpp
  test_rolling_resistance.cpp
  test_broken_plugins.cpp
  test_energy.cpp
  test_broad_phase.cpp
  test_liner.cpp
  test_lifter_face.cpp
  test_geometries.cpp
  test_profile.cpp
  test_scene.cpp
  test_scene_include.cpp
  test_mser.cpp
  test_warm_up.cpp
  test_settled_bed.cpp
  test_scene_pairs.cpp
  test_materials.cpp
  test_materials_3d.cpp
  test_material_pair_commands.cpp
  test_mill.cpp
  test_target_ci.cpp
  test_cli.cpp
  test_formulas.cpp
  test_gross_power.cpp
  test_study.cpp
  test_example_studies.cpp
  test_sweep.cpp
  test_observers.cpp
  test_observers_3d.cpp
  test_power_fit.cpp
  test_calibrate_power.cpp
  test_convergence.cpp
  test_extreme_cases.cpp
  test_single_contact.cpp
  test_single_contact_3d.cpp
  test_contact_calibration.cpp
  test_history_reference.cpp
  test_study_plots.cpp
  test_uncertainty.cpp
  test_joint_fit.cpp
  test_closure_fit.cpp
  test_reliability.cpp
  test_scene_property.cpp
  test_engine_3d.cpp
  test_end_walls.cpp
  test_mill_3d_run.cpp
  test_slab_run.cpp
  test_slab_checkpoint.cpp
  test_engine_3d_renumber.cpp
  test_slab_vtk.cpp
  test_mill_vtk.cpp
  test_slab_pictures.cpp
)
target_link_libraries(millsim_tests PRIVATE millsim_uncertainty millsim_study millsim_run millsim_output millsim_observe
                      millsim_formulas millsim_setup millsim_conformance millsim_calibrate millsim_scene millsim_core3d millsim_core
                      millsim_plugins millsim_stats fmt::fmt GTest::gtest_main millsim_warnings)
target_compile_definitions(millsim_tests PRIVATE
  MILLSIM_TEST_PLUGIN_DIR="${MILLSIM_PLUGIN_OUTPUT_DIR}"
  MILLSIM_BROKEN_PLUGIN_DIR="${MILLSIM_BROKEN_PLUGIN_DIR}"
  MILLSIM_LAW_TEST_PLUGIN_DIR="${MILLSIM_LAW_TEST_PLUGIN_DIR}"
  MILLSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MILLSIM_TEST_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch"
  MILLSIM_CLI="$<TARGET_FILE:millsim>"
  $<$<BOOL:${MILLSIM_WITH_MPI}>:MILLSIM_MPIEXEC="${MPIEXEC_EXECUTABLE}">)
add_dependencies(millsim_tests millsim millsim_plugin_modules ${MILLSIM_BROKEN_PLUGIN_TARGETS}
                 ${MILLSIM_LAW_TEST_PLUGIN_TARGETS})
gtest_discover_tests(millsim_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

# The SDK: install, build examples/plugin-template out of tree, run its scene.
add_test(NAME sdk.out_of_tree_plugin
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sdk_out_of_tree.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR})
set_tests_properties(sdk.out_of_tree_plugin PROPERTIES TIMEOUT 600)

# VTK output read back with VTK's own Python reader (Debian python3-vtk9, which test.sh
# installs); fails, not skips, when the module is missing.
# Debian's interpreter, where python3-vtk9 installs (not a python3 earlier on PATH).
find_program(MILLSIM_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT MILLSIM_SYSTEM_PYTHON)
  set(MILLSIM_SYSTEM_PYTHON python3)
endif()
add_test(NAME observers.vtk_files_open_in_vtk
         COMMAND ${MILLSIM_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_vtk_output.py $<TARGET_FILE:millsim>
                 ${CMAKE_CURRENT_SOURCE_DIR}/scenes/small_mill.toml ${CMAKE_CURRENT_BINARY_DIR}/vtk_check)
set_tests_properties(observers.vtk_files_open_in_vtk PROPERTIES TIMEOUT 300)
add_test(NAME observers.vtk_files_open_in_vtk_3d
         COMMAND ${MILLSIM_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_vtk_output_3d.py $<TARGET_FILE:millsim>
                 ${CMAKE_CURRENT_SOURCE_DIR}/scenes/small_slab.toml ${CMAKE_CURRENT_BINARY_DIR}/vtk_check_3d)
set_tests_properties(observers.vtk_files_open_in_vtk_3d PROPERTIES TIMEOUT 300)
add_test(NAME observers.vtk_files_open_in_vtk_mill_3d
         COMMAND ${MILLSIM_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_vtk_output_3d.py $<TARGET_FILE:millsim>
                 ${CMAKE_CURRENT_SOURCE_DIR}/scenes/small_mill_3d.toml ${CMAKE_CURRENT_BINARY_DIR}/vtk_check_mill_3d)
set_tests_properties(observers.vtk_files_open_in_vtk_mill_3d PROPERTIES TIMEOUT 300)

# The rooms of docs/architecture.md against the targets' links and the sources' #include lines.
add_test(NAME architecture.rooms
         COMMAND ${MILLSIM_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_architecture.py
                 ${PROJECT_SOURCE_DIR}/docs/architecture.md ${PROJECT_SOURCE_DIR}/framework/src
                 ${PROJECT_BINARY_DIR}/room_links.txt)

# The Python module against the CLI of the same build (framework/python). A build configured
# without it (no pybind11) skips this test, saying why.
if(MILLSIM_WITH_PYTHON)
  add_test(NAME python.module
           COMMAND ${MILLSIM_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_python_module.py
                   $<TARGET_FILE:millsim> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/python_check)
  set_tests_properties(python.module PROPERTIES TIMEOUT 300
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
  add_test(NAME python.installed
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python_installed.sh ${MILLSIM_PYTHON_EXECUTABLE}
                   ${PROJECT_BINARY_DIR} ${MILLSIM_PYTHON_INSTALL_DIR})
  set_tests_properties(python.installed PROPERTIES TIMEOUT 300)
  # Contact laws written in NumPy against the C++ plugins (framework/python/contact_law_binding.cpp).
  add_test(NAME python.contact_law
           COMMAND ${MILLSIM_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_python_contact_law.py
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.contact_law PROPERTIES TIMEOUT 600
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
  # The notebooks of examples/notebooks/ executed (Debian python3-nbconvert, python3-ipykernel,
  # python3-matplotlib); any error in a cell fails the test.
  file(GLOB notebooks ${PROJECT_SOURCE_DIR}/examples/notebooks/*.ipynb)
  foreach(notebook IN LISTS notebooks)
    get_filename_component(name ${notebook} NAME_WE)
    add_test(NAME python.notebook.${name}
             COMMAND ${MILLSIM_PYTHON_EXECUTABLE} -m nbconvert --to notebook --execute ${notebook}
                     --output-dir ${CMAKE_CURRENT_BINARY_DIR}/notebooks)
    set_tests_properties(python.notebook.${name} PROPERTIES TIMEOUT 600
                         ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
  endforeach()
else()
  add_test(NAME python.module
           COMMAND sh -c "echo 'skipped: configured without the Python module (MILLSIM_WITH_PYTHON is OFF: no pybind11; Debian: pybind11-dev)'; exit 77")
  set_tests_properties(python.module PROPERTIES SKIP_RETURN_CODE 77)
  add_test(NAME python.contact_law
           COMMAND sh -c "echo 'skipped: configured without the Python module (MILLSIM_WITH_PYTHON is OFF: no pybind11; Debian: pybind11-dev)'; exit 77")
  set_tests_properties(python.contact_law PROPERTIES SKIP_RETURN_CODE 77)
endif()
