hopsim_add_test(monopod_cli LABELS cli monopod SOURCES monopod_cli_test.cpp)
add_dependencies(monopod_cli monopod)
