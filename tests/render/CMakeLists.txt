# Rendering on lavapipe with validation and synchronization validation on.
add_executable(render_tests box_render_test.cpp frame_graph_test.cpp ray_box.cpp atmosphere_render_test.cpp
  atmosphere_render_support.cpp fast_sky_test.cpp sky_skipping_test.cpp outdoor_scene.cpp golden_image_test.cpp
  memory_exhaustion_test.cpp frustum_culling_test.cpp lighting_split_test.cpp large_ground_test.cpp
  shadow_render_test.cpp)
skyglass_warnings(render_tests)
target_link_libraries(render_tests PRIVATE skyglass_renderer skyglass_sun skyglass_io skyglass_test_support GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE SKYGLASS_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
  SKYGLASS_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
gtest_discover_tests(render_tests TEST_PREFIX "render." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "SKYGLASS_VALIDATION=1" ENVIRONMENT_MODIFICATION "SKYGLASS_LUT_CACHE=set:off" TIMEOUT 600)

# glTF sample models with a pass/fail look, and a sweep of the shared pool.
add_executable(model_render_tests model_render.cpp gltf_pass_fail_test.cpp gltf_orientation_test.cpp
  gbuffer_variants_test.cpp
  shared_models_render_test.cpp texture_fidelity_test.cpp)
skyglass_warnings(model_render_tests)
target_link_libraries(model_render_tests PRIVATE skyglass_renderer skyglass_io skyglass_test_support GTest::gtest_main)
target_include_directories(model_render_tests PRIVATE ${PROJECT_SOURCE_DIR})
if(NOT DEFINED SKYGLASS_SHARED_ASSET_DIR)
  set(SKYGLASS_SHARED_ASSET_DIR "${PROJECT_SOURCE_DIR}/../shared/assets/gltf")
endif()
target_compile_definitions(model_render_tests PRIVATE SKYGLASS_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
  SKYGLASS_SHARED_ASSET_DIR="${SKYGLASS_SHARED_ASSET_DIR}")
gtest_discover_tests(model_render_tests TEST_PREFIX "render." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "SKYGLASS_VALIDATION=1" ENVIRONMENT_MODIFICATION "SKYGLASS_LUT_CACHE=set:off" TIMEOUT 600)
