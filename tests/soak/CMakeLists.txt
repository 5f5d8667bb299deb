# The soak test (label soak, excluded from tools/run-tests.sh's default run):
#   ctest --test-dir build -L soak --output-on-failure
add_executable(soak_tests soak_test.cpp)
skyglass_warnings(soak_tests)
target_link_libraries(soak_tests PRIVATE skyglass_renderer skyglass_test_support GTest::gtest_main)
target_include_directories(soak_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(soak_tests PRIVATE SKYGLASS_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
gtest_discover_tests(soak_tests TEST_PREFIX "soak." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "SKYGLASS_VALIDATION=1" ENVIRONMENT_MODIFICATION "SKYGLASS_LUT_CACHE=set:off" TIMEOUT 1800 LABELS soak)
