# Tracking mode: every robot and gait at its commanded speeds, as perturbed ensembles (regression).
hopsim_add_test(tracking_regression LABELS tracking regression SOURCES tracking_test.cpp turning_test.cpp path_test.cpp TIMEOUT 300)
