# Smoke tests of the transparency samples (samples/viewer): each registered
# technique headless, and in a window on a virtual X server (xvfb-run), for 3
# frames at 320x180 with validation on.
get_property(SKYGLASS_TESTED_SAMPLES GLOBAL PROPERTY SKYGLASS_TRANSPARENCY_TECHNIQUES)

add_executable(png_check png_check.cpp)
skyglass_warnings(png_check)
target_link_libraries(png_check PRIVATE skyglass_io)

add_executable(viewer_tests viewer_test.cpp)
skyglass_warnings(viewer_tests)
target_link_libraries(viewer_tests PRIVATE skyglass_viewer GTest::gtest_main)
gtest_discover_tests(viewer_tests TEST_PREFIX "samples.viewer." DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT_MODIFICATION "SKYGLASS_LUT_CACHE=set:off")


find_program(XVFB_RUN xvfb-run)
foreach(technique ${SKYGLASS_TESTED_SAMPLES})
  set(sample skyglass-sample-${technique})
  add_test(NAME samples.${technique}.headless COMMAND ${CMAKE_COMMAND}
    -DSAMPLE=$<TARGET_FILE:${sample}> -DFRAMES=3 -DPNG_CHECK=$<TARGET_FILE:png_check>
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${technique}-headless
    -P ${CMAKE_CURRENT_SOURCE_DIR}/sample_smoke_test.cmake)
  set_tests_properties(samples.${technique}.headless PROPERTIES ENVIRONMENT "SKYGLASS_VALIDATION=1" ${SKYGLASS_SHARED_LUT_CACHE_PROPERTIES} TIMEOUT 300)
  if(XVFB_RUN)
    add_test(NAME samples.${technique}.window COMMAND ${CMAKE_COMMAND}
      -DSAMPLE=$<TARGET_FILE:${sample}> -DFRAMES=3 -DPNG_CHECK=$<TARGET_FILE:png_check> -DXVFB_RUN=${XVFB_RUN}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${technique}-window
      -P ${CMAKE_CURRENT_SOURCE_DIR}/sample_smoke_test.cmake)
    set_tests_properties(samples.${technique}.window PROPERTIES ENVIRONMENT "SKYGLASS_VALIDATION=1" ${SKYGLASS_SHARED_LUT_CACHE_PROPERTIES} TIMEOUT 300)
  else()
    message(WARNING "xvfb-run not found: the windowed sample tests are not registered (tools/install-deps.sh)")
  endif()
endforeach()
