# libFuzzer targets for the loaders (-DLOOKOUT_FUZZ=ON with clang; not in the
# default build). scripts/fuzz builds them in build-sanitize/ and runs each
# for a while from the seeds in corpus/TARGET/ plus the scenario library.
foreach(target scenario overrides map_yaml map_image pose_file track_file)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_scenario PRIVATE lookout_scenarios)
target_link_libraries(fuzz_overrides PRIVATE lookout_scenarios)
target_link_libraries(fuzz_map_yaml PRIVATE lookout_sim)
target_link_libraries(fuzz_map_image PRIVATE lookout_sim)
target_link_libraries(fuzz_pose_file PRIVATE lookout_sim)
target_link_libraries(fuzz_track_file PRIVATE lookout_agents)
