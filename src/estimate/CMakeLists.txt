# Sensors -> Estimate: filtered rates, contact phases, ground times, virtual legs.
hopsim_library(hopsim_estimate SOURCES estimator.cpp foothold_plane.cpp LINK hopsim_spec)
