# io_tests: atomic writes, EXR and PNG round trips, the cache directory, error messages.
add_executable(io_tests
  atomic_write_test.cpp
  exr_test.cpp
  file_cache_test.cpp
  png_test.cpp)
skyglass_warnings(io_tests)
target_link_libraries(io_tests PRIVATE skyglass_io GTest::gtest_main)
gtest_discover_tests(io_tests TEST_PREFIX "io." DISCOVERY_TIMEOUT 30)
