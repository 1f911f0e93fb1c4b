# Built only in a clang build with MILLSIM_FUZZ=ON (scripts/fuzz.sh): the scene reader, the
# liner profile reader and the checkpoint reader.
foreach(target fuzz_scene_reader fuzz_liner_profile fuzz_checkpoint)
  add_executable(${target} ${target}.cpp)
  add_dependencies(${target} linear_spring_dashpot rectangular_lifters)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_scene_reader PRIVATE millsim_scene millsim_warnings)
target_link_libraries(fuzz_liner_profile PRIVATE millsim_scene millsim_warnings)
target_link_libraries(fuzz_checkpoint PRIVATE millsim_run millsim_warnings)
