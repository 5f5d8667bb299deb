# Benchmarks: executables that print figures (Markdown, optional CSV); never tests.
add_executable(skyglass-bench-transparency transparency_bench.cpp)
skyglass_warnings(skyglass-bench-transparency)
target_link_libraries(skyglass-bench-transparency PRIVATE skyglass_renderer)
set_target_properties(skyglass-bench-transparency PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
