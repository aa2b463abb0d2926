# Files in and out: atomic writers, data paths, numbers as text.
hopsim_library(hopsim_io SOURCES atomic_file.cpp data_paths.cpp number_format.cpp LINK hopsim_core Threads::Threads)
