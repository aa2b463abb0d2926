# Robot files and gaits: validated, constant data.
hopsim_library(hopsim_spec SOURCES robot_kind.cpp robot_spec.cpp gait.cpp LINK hopsim_io)
