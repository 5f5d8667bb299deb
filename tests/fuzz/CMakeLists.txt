# libFuzzer targets (SKYGLASS_FUZZ=ON, clang): the glTF/GLB loader and the
# scene-file parser. Each is also a CTest test (label "fuzz") that fuzzes for
# SKYGLASS_FUZZ_SECONDS from the committed seeds; tools/run-fuzz.sh runs them
# in CI. New corpus entries go to <build>/fuzz-corpus/<name>, crash inputs to
# <build>/fuzz-artifacts/; a crash input becomes a regression test in
# tests/scene (normal build) once the loader is fixed.
set(SKYGLASS_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz CTest test runs")

function(skyglass_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  skyglass_warnings(${name})
  target_link_libraries(${name} PRIVATE skyglass_scene)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(work ${CMAKE_BINARY_DIR}/fuzz-corpus/${name})
  set(artifacts ${CMAKE_BINARY_DIR}/fuzz-artifacts)
  file(MAKE_DIRECTORY ${work} ${artifacts})
  # -timeout: one input taking longer is a hang, reported as a crash.
  # -rss_limit_mb / -malloc_limit_mb: an input asking for more is a bug
  # (the loader must refuse absurd sizes before allocating them).
  add_test(NAME fuzz.${name}
           COMMAND ${name} -max_total_time=${SKYGLASS_FUZZ_SECONDS} -timeout=20
                   -rss_limit_mb=2048 -malloc_limit_mb=1024 -print_final_stats=1
                   -dict=${CMAKE_CURRENT_SOURCE_DIR}/${ARGV1}
                   -artifact_prefix=${artifacts}/${name}-
                   ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${ARGV2})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0")
endfunction()

skyglass_fuzz_target(fuzz_gltf gltf.dict gltf)
skyglass_fuzz_target(fuzz_scene_file scene_file.dict scene_file)
target_compile_definitions(fuzz_scene_file PRIVATE
  SKYGLASS_FUZZ_SCENE_DIR="${PROJECT_SOURCE_DIR}/assets/scenes")
