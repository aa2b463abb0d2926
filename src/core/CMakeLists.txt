# The step's data and its building blocks: geometry, Euler angles, filters, contact phases.
hopsim_library(hopsim_core SOURCES geometry.cpp euler_angles.cpp filters.cpp contact_phase.cpp height_grid.cpp LINK Eigen3::Eigen)
