# Gait switches during a run (issue 13): every ordered transition as perturbed ensembles (regression).
hopsim_add_test(transition_regression LABELS transitions regression SOURCES gait_transition_test.cpp TIMEOUT 600)
