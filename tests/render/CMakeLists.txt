# Rendering on lavapipe with validation and synchronization validation on.
add_executable(render_tests box_render_test.cpp frame_graph_test.cpp ray_box.cpp)
skyglass_warnings(render_tests)
target_link_libraries(render_tests PRIVATE skyglass_renderer skyglass_test_support GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE SKYGLASS_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
gtest_discover_tests(render_tests TEST_PREFIX "render." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "SKYGLASS_VALIDATION=1" TIMEOUT 600)
