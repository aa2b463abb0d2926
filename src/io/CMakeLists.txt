# Files in and out: atomic writers, data paths, numbers as text, TOML schemas.
hopsim_library(hopsim_io SOURCES atomic_file.cpp data_paths.cpp gnuplot.cpp input_file.cpp number_format.cpp toml_schema.cpp
  LINK hopsim_core Threads::Threads PkgConfig::TOMLPP)
