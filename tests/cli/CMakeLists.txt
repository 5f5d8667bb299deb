# The `skyglass` executable end to end: argument errors, bad files, outputs.
add_executable(cli_tests cli_options_test.cpp cli_process_test.cpp luts_process_test.cpp bench_process_test.cpp
  lut_cache_process_test.cpp)
skyglass_warnings(cli_tests)
target_link_libraries(cli_tests PRIVATE skyglass_cli_lib skyglass_io GTest::gtest_main)
add_dependencies(cli_tests skyglass skyglass-bench)
target_compile_definitions(cli_tests PRIVATE
  SKYGLASS_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
  SKYGLASS_EXECUTABLE="$<TARGET_FILE:skyglass>"
  SKYGLASS_BENCH_EXECUTABLE="$<TARGET_FILE:skyglass-bench>")
gtest_discover_tests(cli_tests TEST_PREFIX "cli." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "SKYGLASS_VALIDATION=1" ENVIRONMENT_MODIFICATION "SKYGLASS_LUT_CACHE=set:off" TIMEOUT 600)
