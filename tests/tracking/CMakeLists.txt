# Tracking mode: every robot and gait at its commanded speeds, turning, on paths, through step changes of the command and pushed (the 3D bound), as perturbed ensembles (regression).
hopsim_add_test(tracking_regression LABELS tracking regression SOURCES tracking_test.cpp turning_test.cpp path_test.cpp step_changes_test.cpp push_recovery_test.cpp LIBRARIES hopsim_study TIMEOUT 300)
