find_package(benchmark REQUIRED)
# The linear law is also compiled in, to compare it against the same law loaded as a plugin.
add_executable(millsim_bench bench_engine.cpp bench_contact_laws.cpp
               ${PROJECT_SOURCE_DIR}/plugins/linear_spring_dashpot/linear_spring_dashpot.cpp)
target_link_libraries(millsim_bench PRIVATE millsim_setup millsim_scene millsim_observe millsim_core
                      benchmark::benchmark fmt::fmt
                      millsim_warnings)
add_dependencies(millsim_bench linear_spring_dashpot rectangular_lifters)

# Side by side with LIGGGHTS: the files it reads, written by millsim (2D slice, 3D slab).
add_library(millsim_liggghts_files STATIC liggghts_files.cpp)
target_link_libraries(millsim_liggghts_files PUBLIC millsim_plugins PRIVATE fmt::fmt millsim_warnings)
add_executable(millsim_liggghts_input liggghts_input.cpp)
target_link_libraries(millsim_liggghts_input PRIVATE millsim_liggghts_files millsim_setup millsim_scene
                      millsim_core fmt::fmt millsim_warnings)
add_dependencies(millsim_liggghts_input linear_spring_dashpot rectangular_lifters)
add_executable(millsim_liggghts_input_3d liggghts_input_3d.cpp)
target_link_libraries(millsim_liggghts_input_3d PRIVATE millsim_liggghts_files millsim_setup
                      millsim_scene millsim_core3d fmt::fmt millsim_warnings)
target_compile_definitions(millsim_liggghts_input_3d PRIVATE MILLSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(millsim_liggghts_input_3d linear_spring_dashpot rectangular_lifters)

# The 3D engine on the standard mill as a periodic slab, or from a 3D run's checkpoint; a whole
# mill's VTK frame.
add_executable(millsim_bench_3d bench_slab_3d.cpp)
target_link_libraries(millsim_bench_3d PRIVATE millsim_run millsim_setup millsim_scene millsim_observe
                      millsim_core3d benchmark::benchmark millsim_warnings)
target_compile_definitions(millsim_bench_3d PRIVATE MILLSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(millsim_bench_3d linear_spring_dashpot rectangular_lifters)
