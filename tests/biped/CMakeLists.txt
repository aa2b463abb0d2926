# Biped: the 60 s perturbed ensembles (regression) and its frames.
hopsim_add_test(biped_regression LABELS biped regression SOURCES biped_regression_test.cpp TIMEOUT 300)
hopsim_add_test(biped_frames LABELS biped render SOURCES biped_frames_test.cpp LIBRARIES hopsim_render TIMEOUT 300)
add_dependencies(biped_frames biped)
