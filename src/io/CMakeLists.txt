# Files in and out: atomic writers, data paths.
hopsim_library(hopsim_io SOURCES atomic_file.cpp data_paths.cpp LINK hopsim_core Threads::Threads)
