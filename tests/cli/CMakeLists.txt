hopsim_add_test(monopod_cli LABELS cli monopod SOURCES monopod_cli_test.cpp)
hopsim_add_test(bad_input_cli LABELS cli SOURCES bad_input_test.cpp TIMEOUT 300)
add_dependencies(monopod_cli monopod)
add_dependencies(bad_input_cli monopod biped quadruped)
