# Monopod 2D and 3D: perturbed ensembles and window statistics against the thesis's figures.
hopsim_add_test(monopod_regression LABELS regression monopod SOURCES monopod_regression_test.cpp TIMEOUT 300)
