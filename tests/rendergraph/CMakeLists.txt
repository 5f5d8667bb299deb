# Unit tests of the render-graph compiler: plain data in, plain data out, no GPU.
add_executable(rendergraph_tests
  rg_test_util.cpp
  access_info_test.cpp
  allocate_test.cpp
  barriers_test.cpp
  cache_test.cpp
  conditional_test.cpp
  cull_test.cpp
  declare_test.cpp
  errors_test.cpp
  frame_test.cpp
  schedule_test.cpp
)
target_link_libraries(rendergraph_tests PRIVATE skyglass_rendergraph GTest::gtest_main)
skyglass_warnings(rendergraph_tests)
# The Graphviz check runs `dot -Tsvg` on a dump when dot is installed (it skips otherwise).
find_program(SKYGLASS_DOT_EXECUTABLE dot)
if(SKYGLASS_DOT_EXECUTABLE)
  target_compile_definitions(rendergraph_tests PRIVATE SKYGLASS_DOT_EXECUTABLE="${SKYGLASS_DOT_EXECUTABLE}")
endif()
gtest_discover_tests(rendergraph_tests TEST_PREFIX "rendergraph." DISCOVERY_TIMEOUT 30)
