# bench_tests: the benchmarks' CPU helpers (image metrics), no device.
add_executable(bench_tests image_metrics_test.cpp)
skyglass_warnings(bench_tests)
target_link_libraries(bench_tests PRIVATE skyglass_image_metrics GTest::gtest_main)
gtest_discover_tests(bench_tests TEST_PREFIX "bench." DISCOVERY_TIMEOUT 30)
