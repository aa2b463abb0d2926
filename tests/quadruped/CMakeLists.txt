# Quadruped: the gait table and virtual-leg laws (unit), the 60 s perturbed
# ensembles of each gait that holds, pair synchronisation and determinism (regression).
hopsim_add_test(quadruped_unit_tests LABELS quadruped unit SOURCES quadruped_laws_test.cpp)
hopsim_add_test(quadruped_regression LABELS quadruped regression SOURCES quadruped_regression_test.cpp TIMEOUT 300)
