find_package(benchmark REQUIRED)
add_executable(monopod_bench monopod_bench.cpp)
target_link_libraries(monopod_bench PRIVATE hopsim_test_support benchmark::benchmark)
