# core_tests: BlockAllocator and format facts on the CPU; everything else (the
# render graph's imports included) on a real device (lavapipe in CI) through skyglass::test::VulkanTest, validation always on.
if(NOT TARGET skyglass_test_support)
  # The top level does not list tests/support; the first suite that needs it adds it.
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/support ${CMAKE_BINARY_DIR}/tests/support)
endif()

add_executable(core_tests
  block_allocator_test.cpp
  buffer_test.cpp
  context_test.cpp
  errors_test.cpp
  formats_test.cpp
  graph_imports_test.cpp
  helper_lane_lod_test.cpp
  image_test.cpp
  memory_test.cpp
  object_counts_test.cpp
  timing_test.cpp
  validation_test.cpp)
skyglass_warnings(core_tests)
target_link_libraries(core_tests PRIVATE skyglass_test_support skyglass_core skyglass_rendergraph_executor
  GTest::gtest_main)
gtest_discover_tests(core_tests TEST_PREFIX "core." DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 60)
