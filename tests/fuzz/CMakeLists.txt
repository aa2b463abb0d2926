# libFuzzer targets for every file format a user can hand HopSim. Build with
# clang and -DHOPSIM_FUZZ=ON (which instruments the whole tree); each target
# takes its committed seed corpus in corpus/<name>/.
foreach(target robot_spec telemetry_log study_file command_schedule terrain)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE hopsim_study)
  target_compile_definitions(fuzz_${target} PRIVATE HOPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_study_file PRIVATE hopsim_study)
