# CPU tests of the renderer's frame-building rules (no device).
add_executable(renderer_tests
  frame_blackboard_test.cpp
  frame_shape_test.cpp
)
target_link_libraries(renderer_tests PRIVATE skyglass_renderer GTest::gtest_main)
skyglass_warnings(renderer_tests)
gtest_discover_tests(renderer_tests TEST_PREFIX "renderer." DISCOVERY_TIMEOUT 30)
