cmake_minimum_required(VERSION 3.22)
project(millsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MILLSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MILLSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(MILLSIM_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(MILLSIM_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MILLSIM_FUZZ "Build the libFuzzer targets (clang only; implies the sanitizers)" OFF)

if(MILLSIM_SANITIZE OR MILLSIM_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MILLSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MILLSIM_FUZZ needs clang (libFuzzer)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Everything lands next to the CLI: build/bin/millsim, build/lib/millsim/plugins/*.so
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(MILLSIM_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/lib/millsim/plugins)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(tomlplusplus 3.3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# Neither flag changes a result: sqrt need not set errno, and floating-point operations may
# be computed speculatively (which lets the compiler turn short branches into selects).
add_compile_options($<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno>
                    $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-trapping-math>)

add_library(millsim_warnings INTERFACE)
target_compile_options(millsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wconversion -Wno-sign-conversion
                       $<$<BOOL:${MILLSIM_WARNINGS_AS_ERRORS}>:-Werror>)

# Every in-tree plugin: millsim_add_plugin() adds itself, and the CLI and the tests depend on
# this, so that adding a plugin in the tree is one millsim_add_plugin() line.
add_custom_target(millsim_plugin_modules)
include(cmake/MillsimPlugin.cmake)

add_subdirectory(framework)
add_subdirectory(plugins)
add_subdirectory(geometries)

# The CMake package for out-of-tree plugins: lib/cmake/millsim/.
include(CMakePackageConfigHelpers)
file(STRINGS framework/include/millsim/plugin_api.h abi_line REGEX "#define MILLSIM_ABI_MAJOR")
string(REGEX MATCH "[0-9]+" MILLSIM_ABI_MAJOR "${abi_line}")
set(MILLSIM_CMAKE_DIR lib/cmake/millsim)
install(EXPORT millsimTargets NAMESPACE millsim:: DESTINATION ${MILLSIM_CMAKE_DIR})
configure_package_config_file(cmake/millsimConfig.cmake.in
  ${PROJECT_BINARY_DIR}/millsimConfig.cmake INSTALL_DESTINATION ${MILLSIM_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/millsimConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/millsimConfig.cmake
  ${PROJECT_BINARY_DIR}/millsimConfigVersion.cmake cmake/MillsimPlugin.cmake
  DESTINATION ${MILLSIM_CMAKE_DIR})

if(MILLSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MILLSIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(MILLSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
