# Quadruped: the 60 s perturbed ensembles of each gait, pair synchronisation and determinism (regression).
hopsim_add_test(quadruped_regression LABELS quadruped regression SOURCES quadruped_regression_test.cpp TIMEOUT 300)
