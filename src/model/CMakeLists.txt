# The only layer that touches ODE.
hopsim_library(hopsim_model SOURCES model.cpp model_bodies.cpp ode_runtime.cpp LINK hopsim_spec hopsim_terrain PkgConfig::ODE)
