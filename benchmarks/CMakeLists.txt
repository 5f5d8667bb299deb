# skyglass-bench: benchmark executables (not tests). Each subcommand prints a
# Markdown table and writes CSV with --csv FILE. A CTest smoke run checks the
# output format at tiny sizes (tests/cli/bench_process_test.cpp); no timing
# is asserted anywhere.
add_executable(skyglass-bench skyglass_bench.cpp precompute_bench.cpp)
skyglass_warnings(skyglass-bench)
target_include_directories(skyglass-bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(skyglass-bench PRIVATE skyglass_atmosphere_passes)
target_compile_definitions(skyglass-bench PRIVATE SKYGLASS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(skyglass-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})


# Transparency techniques: cost and error of each on a layer stack.
add_executable(skyglass-bench-transparency transparency_bench.cpp)
skyglass_warnings(skyglass-bench-transparency)
target_link_libraries(skyglass-bench-transparency PRIVATE skyglass_renderer)
set_target_properties(skyglass-bench-transparency PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Sky paths: full (per-pixel tables) against fast (sky-view LUT + froxels), cost and error.
add_executable(skyglass-bench-sky-path sky_path_bench.cpp)
skyglass_warnings(skyglass-bench-sky-path)
target_link_libraries(skyglass-bench-sky-path PRIVATE skyglass_renderer skyglass_sun)
target_compile_definitions(skyglass-bench-sky-path PRIVATE SKYGLASS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(skyglass-bench-sky-path PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
