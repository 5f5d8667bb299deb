# CPU tests of the renderer's frame building, real frame graphs included: a
# Renderer on a core::NoDevice context declares and compiles them with no device.
add_executable(renderer_tests
  frame_blackboard_test.cpp
  frame_graph_test.cpp
  frame_shape_test.cpp
  no_device_context_test.cpp
  technique_registry_test.cpp
  atmosphere_cache_stages_test.cpp
  shadow_cascades_test.cpp
)
target_link_libraries(renderer_tests PRIVATE skyglass_renderer GTest::gtest_main)
skyglass_warnings(renderer_tests)
target_compile_definitions(renderer_tests PRIVATE SKYGLASS_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
# The build's list of techniques (passes/transparency/CMakeLists.txt), which must match the registry.
get_property(techniques GLOBAL PROPERTY SKYGLASS_TRANSPARENCY_TECHNIQUES)
list(JOIN techniques "|" techniques)
target_compile_definitions(renderer_tests PRIVATE SKYGLASS_BUILD_TECHNIQUES="${techniques}")
find_program(SKYGLASS_DOT_EXECUTABLE dot)
if(SKYGLASS_DOT_EXECUTABLE)
  target_compile_definitions(renderer_tests PRIVATE SKYGLASS_DOT_EXECUTABLE="${SKYGLASS_DOT_EXECUTABLE}")
endif()
gtest_discover_tests(renderer_tests TEST_PREFIX "renderer." DISCOVERY_TIMEOUT 30)
