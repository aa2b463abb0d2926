# Parameter-study tests (ctest -L study) and the sweep benchmark (not a test).
hopsim_add_test(study_file_test LABELS study SOURCES study_file_test.cpp LIBRARIES hopsim_study)
hopsim_add_test(study_run_test LABELS study SOURCES study_run_test.cpp LIBRARIES hopsim_study)
hopsim_add_test(study_trend_test LABELS study SOURCES study_trend_test.cpp LIBRARIES hopsim_study)
foreach(test study_file_test study_run_test study_trend_test)
  add_dependencies(${test} hopsweep)
endforeach()

if(HOPSIM_BENCHMARKS)
  add_executable(sweep_bench ${PROJECT_SOURCE_DIR}/tests/bench/sweep_bench.cpp)
  target_link_libraries(sweep_bench PRIVATE hopsim_study)
endif()
