# atmosphere_tests: CPU reference integrators and the issue-3 checks of the
# Bruneton precomputation on lavapipe (validation + sync validation on).
if(NOT TARGET skyglass_test_support)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/support ${CMAKE_BINARY_DIR}/tests/support)
endif()

add_executable(atmosphere_tests
  cpu_reference.cpp
  parameters_test.cpp
  transmittance_test.cpp
  single_scattering_test.cpp
  smoke_test.cpp
  cache_test.cpp
  physics_test.cpp
  haze_convergence_test.cpp
  extremes_test.cpp
  adaptive_orders_test.cpp
  overrides_test.cpp
  spectrum_test.cpp
  wavelengths_test.cpp
  lut_cache_test.cpp
  horizon_continuity_test.cpp)
skyglass_warnings(atmosphere_tests)
target_compile_definitions(atmosphere_tests PRIVATE SKYGLASS_SHADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}/shaders")
target_link_libraries(atmosphere_tests PRIVATE skyglass_atmosphere_passes skyglass_test_support GTest::gtest_main)
gtest_discover_tests(atmosphere_tests TEST_PREFIX "atmosphere." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "SKYGLASS_VALIDATION=1" ENVIRONMENT_MODIFICATION "SKYGLASS_LUT_CACHE=set:off" TIMEOUT 300)

# Diagnostic, not a test: the tables' interpolation error with exact texel values
# (docs/atmosphere-luts.md, "Accuracy of single scattering between texels").
add_executable(atmosphere_interpolation_probe interpolation_probe.cpp cpu_reference.cpp)
skyglass_warnings(atmosphere_interpolation_probe)
target_link_libraries(atmosphere_interpolation_probe PRIVATE skyglass_atmosphere Threads::Threads)
