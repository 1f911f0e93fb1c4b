# The Python module: the package millsim (millsim/__init__.py) around the extension _millsim,
# built into build/python (PYTHONPATH=build/python) and installed into
# MILLSIM_PYTHON_INSTALL_DIR. Built when pybind11 is found (Debian: pybind11-dev, with
# python3-dev and python3-numpy).

# Debian's interpreter, where python3-numpy installs (not a python3 earlier on PATH).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
# Python's headers first: pybind11 alone (Debian's pybind11-dev does not pull python3-dev)
# would stop the configuration where they are missing.
find_package(Python 3.7 COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(Python_FOUND AND pybind11_FOUND)
  set(python_module_found ON)
else()
  set(python_module_found OFF)
endif()
option(MILLSIM_WITH_PYTHON "The Python module millsim (needs pybind11 and Python's headers)"
       ${python_module_found})
if(NOT MILLSIM_WITH_PYTHON)
  return()
endif()
if(NOT python_module_found)
  message(FATAL_ERROR "MILLSIM_WITH_PYTHON is ON but pybind11 or Python's headers were not "
                      "found (Debian: pybind11-dev, python3-dev)")
endif()

# The interpreter the module is built for, for the tests.
set(MILLSIM_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "")
set(MILLSIM_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/millsim)
pybind11_add_module(millsim_python MODULE NO_EXTRAS
  module.cpp errors.cpp python_toml.cpp scene_binding.cpp run_binding.cpp sweep_binding.cpp
  contact_law_binding.cpp)
set_target_properties(millsim_python PROPERTIES OUTPUT_NAME _millsim
                      LIBRARY_OUTPUT_DIRECTORY ${MILLSIM_PYTHON_DIR})
target_link_libraries(millsim_python PRIVATE millsim_study millsim_run millsim_output millsim_setup
                      millsim_conformance millsim_calibrate millsim_scene millsim_core
                      millsim_plugins millsim_warnings)
add_dependencies(millsim_python millsim_plugin_modules)

# Where the package finds the plugins: relative to its own folder, in the build tree and
# once installed.
file(RELATIVE_PATH build_plugins ${MILLSIM_PYTHON_DIR} ${MILLSIM_PLUGIN_OUTPUT_DIR})
set(MILLSIM_PYTHON_INSTALL_DIR
    lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages CACHE STRING
    "Where cmake --install puts the Python package millsim (relative to the prefix)")
file(RELATIVE_PATH installed_plugins ${CMAKE_INSTALL_PREFIX}/${MILLSIM_PYTHON_INSTALL_DIR}/millsim
     ${CMAKE_INSTALL_PREFIX}/lib/millsim/plugins)
set(MILLSIM_PLUGIN_DIR_FROM_PACKAGE ${build_plugins})
configure_file(millsim/_paths.py.in ${MILLSIM_PYTHON_DIR}/_paths.py @ONLY)
set(MILLSIM_PLUGIN_DIR_FROM_PACKAGE ${installed_plugins})
configure_file(millsim/_paths.py.in ${CMAKE_CURRENT_BINARY_DIR}/installed/_paths.py @ONLY)
configure_file(millsim/__init__.py ${MILLSIM_PYTHON_DIR}/__init__.py COPYONLY)
configure_file(millsim/contact_law.py ${MILLSIM_PYTHON_DIR}/contact_law.py COPYONLY)

install(TARGETS millsim_python LIBRARY DESTINATION ${MILLSIM_PYTHON_INSTALL_DIR}/millsim)
install(FILES millsim/__init__.py millsim/contact_law.py ${CMAKE_CURRENT_BINARY_DIR}/installed/_paths.py
        DESTINATION ${MILLSIM_PYTHON_INSTALL_DIR}/millsim)
