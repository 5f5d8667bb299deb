# Transparency techniques.
add_executable(transparency_unit_tests pool_sizer_test.cpp frame_blocks_spirv_test.cpp)
skyglass_warnings(transparency_unit_tests)
target_link_libraries(transparency_unit_tests PRIVATE skyglass_transparency_passes skyglass_shaders GTest::gtest_main)
gtest_discover_tests(transparency_unit_tests TEST_PREFIX "transparency.")

# On lavapipe with validation and synchronization validation on.
add_executable(transparency_render_tests plane_stack.cpp transparency_render_test.cpp inferred_transparency_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/render/model_render.cpp alpha_blend_mode_test.cpp)
skyglass_warnings(transparency_render_tests)
target_include_directories(transparency_render_tests PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/render)
target_link_libraries(transparency_render_tests PRIVATE skyglass_renderer skyglass_io skyglass_test_support
  GTest::gtest_main)
target_compile_definitions(transparency_render_tests PRIVATE SKYGLASS_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
  SKYGLASS_SHARED_ASSET_DIR="${PROJECT_SOURCE_DIR}/../shared/assets/gltf")
gtest_discover_tests(transparency_render_tests TEST_PREFIX "transparency." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "SKYGLASS_VALIDATION=1" ENVIRONMENT_MODIFICATION "SKYGLASS_LUT_CACHE=set:off" TIMEOUT 600)
