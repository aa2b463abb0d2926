# Rendering tests (ctest -L render) and the rendering benchmark (not a test).
if(NOT TARGET GTest::gtest_main)
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

add_executable(render_test render_test.cpp)
target_link_libraries(render_test PRIVATE hopsim_render GTest::gtest_main)
# The software rasterizer needs a few seconds for the first frames of each
# test under the sanitizers; the default discovery timeout is too short.
gtest_discover_tests(render_test
  PROPERTIES LABELS render ${HOPSIM_TEST_PROPERTIES}
  DISCOVERY_TIMEOUT 60)

if(HOPSIM_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(render_bench render_bench.cpp)
  target_link_libraries(render_bench PRIVATE hopsim_render benchmark::benchmark ZLIB::ZLIB)
endif()
