# skyglass-bench: benchmark executables (not tests). Each subcommand prints a
# Markdown table and writes CSV with --csv FILE. CTest smoke runs check the
# output format at tiny sizes (tests/cli/bench_process_test.cpp); no timing
# is asserted anywhere.

# The image metrics (RMSE, PSNR, SSIM) are plain CPU code with their own unit
# test (tests/bench).
skyglass_library(skyglass_image_metrics STATIC image_metrics.cpp)

# The scene benchmarks (frames, quality, trade) render through the public
# skyglass::Engine (skyglass_api_internal); the table benchmarks (precompute,
# lut-cache, and trade's table steps) drive the atmosphere nodes on a
# core::Context of their own, as they measure the tables, not frames.
add_executable(skyglass-bench skyglass_bench.cpp bench_common.cpp lut_matrix.cpp bench_scenes.cpp
  precompute_bench.cpp frames_bench.cpp quality_bench.cpp trade_bench.cpp lut_cache_bench.cpp)
skyglass_warnings(skyglass-bench)
target_include_directories(skyglass-bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(skyglass-bench PRIVATE skyglass_image_metrics skyglass_api_internal
  skyglass_atmosphere_passes skyglass_io)
target_compile_definitions(skyglass-bench PRIVATE SKYGLASS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SKYGLASS_BINARY_DIR="${CMAKE_BINARY_DIR}")
set_target_properties(skyglass-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The benchmark scenes (village, traffic, teapots) are generated into the
# build's scenes/ folder, the default --scene-dir of the scene benchmarks.
set(SKYGLASS_BENCH_SCENES ${CMAKE_BINARY_DIR}/scenes/village.json ${CMAKE_BINARY_DIR}/scenes/traffic.json
  ${CMAKE_BINARY_DIR}/scenes/teapots.json)
add_custom_command(OUTPUT ${SKYGLASS_BENCH_SCENES}
  COMMAND skyglass-scenegen --out ${CMAKE_BINARY_DIR}/scenes
  DEPENDS skyglass-scenegen
  COMMENT "Generating the benchmark scenes in ${CMAKE_BINARY_DIR}/scenes")
add_custom_target(skyglass-bench-scenes DEPENDS ${SKYGLASS_BENCH_SCENES})
add_dependencies(skyglass-bench skyglass-bench-scenes)

# Transparency techniques: cost and error of each on a layer stack.
add_executable(skyglass-bench-transparency transparency_bench.cpp)
skyglass_warnings(skyglass-bench-transparency)
target_link_libraries(skyglass-bench-transparency PRIVATE skyglass_api_internal skyglass_scene)
set_target_properties(skyglass-bench-transparency PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Sky paths: full (per-pixel tables) against fast (sky-view LUT + froxels), cost and error.
add_executable(skyglass-bench-sky-path sky_path_bench.cpp)
skyglass_warnings(skyglass-bench-sky-path)
target_link_libraries(skyglass-bench-sky-path PRIVATE skyglass_api_internal)
target_compile_definitions(skyglass-bench-sky-path PRIVATE SKYGLASS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(skyglass-bench-sky-path PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
