# Runs on terrain the robot does not know (issue 14 item 4): perturbed ensembles (regression).
hopsim_add_test(terrain_regression LABELS terrain regression SOURCES blind_terrain_test.cpp foothold_planning_test.cpp TIMEOUT 600)
