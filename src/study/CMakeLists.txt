# Parameter studies: study files, one case's run and its measures, the results
# table and its CSV, the reports, worker processes, sweeps and shard merges.
hopsim_library(hopsim_study SOURCES
  study.cpp
  study_measures.cpp
  case_run.cpp
  summary_serialization.cpp
  worker_pool.cpp
  study_csv.cpp
  study_table.cpp
  study_report.cpp
  study_runner.cpp
  shard_merge.cpp
  LINK hopsim_run)
