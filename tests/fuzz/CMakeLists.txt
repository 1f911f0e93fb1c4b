# Built only in a clang build with MILLSIM_FUZZ=ON (scripts/fuzz.sh).
add_executable(fuzz_scene_reader fuzz_scene_reader.cpp)
target_link_libraries(fuzz_scene_reader PRIVATE millsim_scene millsim_warnings)
target_link_options(fuzz_scene_reader PRIVATE -fsanitize=fuzzer)
add_dependencies(fuzz_scene_reader linear_spring_dashpot rectangular_lifters)
