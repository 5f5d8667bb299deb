# scene_file_tests: the scene-file parser's rejections (with JSON paths) and
# composition; the generator's determinism and the test scenes' view counts.
add_executable(scene_file_tests scene_file_test.cpp scenegen_test.cpp)
skyglass_warnings(scene_file_tests)
target_include_directories(scene_file_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(scene_file_tests PRIVATE skyglass_scene nlohmann_json::nlohmann_json GTest::gtest_main)
add_dependencies(scene_file_tests skyglass-scenegen)
target_compile_definitions(scene_file_tests PRIVATE SKYGLASS_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
  SKYGLASS_SCENEGEN="$<TARGET_FILE:skyglass-scenegen>")
gtest_discover_tests(scene_file_tests TEST_PREFIX "scenes." DISCOVERY_TIMEOUT 30)
