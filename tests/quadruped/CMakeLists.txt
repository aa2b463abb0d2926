# Quadruped: the 60 s perturbed ensembles of each gait, pair synchronisation and determinism (regression).
hopsim_add_test(quadruped_regression LABELS quadruped regression SOURCES quadruped_regression_test.cpp TIMEOUT 300)
# The pronk: 60 s perturbed ensembles in 2D and 3D, thesis and tracking mode (regression).
hopsim_add_test(pronk_regression LABELS quadruped regression SOURCES pronk_regression_test.cpp TIMEOUT 300)
