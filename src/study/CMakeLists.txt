# Parameter studies: study files, worker processes, resumable CSV, tables and maps.
hopsim_library(hopsim_study SOURCES study.cpp study_measures.cpp study_runner.cpp study_table.cpp LINK hopsim_run)
