# The public API: request checking on the CPU, and the Engine end to end on the
# device (validation on and fatal through SKYGLASS_VALIDATION=1).
add_executable(api_request_tests api_request_test.cpp api_lens_test.cpp)
skyglass_warnings(api_request_tests)
target_link_libraries(api_request_tests PRIVATE skyglass_api_internal GTest::gtest_main)
gtest_discover_tests(api_request_tests TEST_PREFIX "api." DISCOVERY_TIMEOUT 60)

# Links only the installed-style target: the test sees what a host sees.
add_executable(api_engine_tests api_engine_test.cpp api_engine_options_test.cpp api_intrinsics_test.cpp)
skyglass_warnings(api_engine_tests)
target_link_libraries(api_engine_tests PRIVATE Skyglass::engine GTest::gtest_main)
target_compile_definitions(api_engine_tests PRIVATE SKYGLASS_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
gtest_discover_tests(api_engine_tests TEST_PREFIX "api." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "SKYGLASS_VALIDATION=1" ENVIRONMENT_MODIFICATION "SKYGLASS_LUT_CACHE=set:off" TIMEOUT 600)

# find_package(Skyglass) from an installed prefix, by a separate project.
add_test(NAME api.install_and_consume COMMAND ${CMAKE_COMMAND}
  -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work
  -DSCENE=${PROJECT_SOURCE_DIR}/assets/gltf/Box/glTF-Binary/Box.glb
  -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer_test.cmake)
set_tests_properties(api.install_and_consume PROPERTIES ENVIRONMENT "SKYGLASS_VALIDATION=1" ${SKYGLASS_SHARED_LUT_CACHE_PROPERTIES} TIMEOUT 600)

add_test(NAME api.embed_rig_smoke COMMAND ${CMAKE_COMMAND}
  -DSCENEGEN=$<TARGET_FILE:skyglass-scenegen> -DRIG=$<TARGET_FILE:skyglass_embed_rig>
  -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/embed-rig-work
  -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_rig_smoke_test.cmake)
# No LUT cache: the test asserts that frame 0 precomputes the tables, which a
# shared cache filled by an earlier test (api.install_and_consume renders with the
# same atmosphere) would skip, depending on the order ctest runs them in.
set_tests_properties(api.embed_rig_smoke PROPERTIES ENVIRONMENT "SKYGLASS_VALIDATION=1;SKYGLASS_LUT_CACHE=off" TIMEOUT 600)
