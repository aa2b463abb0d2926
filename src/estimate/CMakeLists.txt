# Sensors -> Estimate: filtered rates, contact phases, ground times.
hopsim_library(hopsim_estimate SOURCES estimator.cpp LINK hopsim_spec)
