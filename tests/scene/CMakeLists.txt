# scene_tests: the glTF loader against the repo's assets, the shared model
# pool (skipped when absent) and synthetic broken files; the view math.
add_executable(scene_tests
  aabb_test.cpp
  view_test.cpp
  loader_models_test.cpp
  loader_errors_test.cpp
  loader_synthetic_test.cpp
  loader_extensions_test.cpp
  loader_limits_test.cpp
  large_triangles_test.cpp
  blend_draws_test.cpp
  gltf_export_test.cpp)
skyglass_warnings(scene_tests)
target_link_libraries(scene_tests PRIVATE skyglass_scene nlohmann_json::nlohmann_json GTest::gtest_main)
# The shared model pool sits next to the checkout; its sweep skips itself
# when the folder is absent.
set(SKYGLASS_SHARED_ASSET_DIR "${PROJECT_SOURCE_DIR}/../shared/assets/gltf"
    CACHE PATH "Shared third-party glTF pool swept by scene_tests")
target_compile_definitions(scene_tests PRIVATE
  SKYGLASS_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
  SKYGLASS_SHARED_ASSET_DIR="${SKYGLASS_SHARED_ASSET_DIR}"
  SKYGLASS_FUZZ_REGRESSION_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz_regressions")
gtest_discover_tests(scene_tests TEST_PREFIX "scene." DISCOVERY_TIMEOUT 30)
