# One hour of simulated time per robot and gait; not in the default suite
# (ctest -L soak runs it; ctest -LE soak is what CI's default run excludes).
hopsim_add_test(soak_tests LABELS soak SOURCES soak_test.cpp TIMEOUT 3600)
