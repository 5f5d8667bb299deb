add_executable(sun_tests solar_position_test.cpp)
skyglass_warnings(sun_tests)
target_link_libraries(sun_tests PRIVATE skyglass_sun GTest::gtest_main)
gtest_discover_tests(sun_tests TEST_PREFIX "sun.")
