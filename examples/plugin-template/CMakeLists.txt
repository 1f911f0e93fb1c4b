# An out-of-tree contact law for millsim. Build it against an installed millsim:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/millsim/is/installed
#   cmake --build build
# and the plugin is build/plugins/linear_cohesion.so, which scene.toml finds.
cmake_minimum_required(VERSION 3.22)
project(linear_cohesion LANGUAGES CXX)

find_package(millsim 0.1 REQUIRED)

# One line per plugin: the name must equal the `name` the law registers.
millsim_add_plugin(linear_cohesion linear_cohesion.cpp)
