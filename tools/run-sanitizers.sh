#!/usr/bin/env bash
# The sanitizer build (ASan + UBSan, SKYGLASS_SANITIZE=ON, GCC) in build-asan/:
# builds the CPU test suites (scene, scene files, render graph, the real frame
# graphs on a NoDevice context, sun, image I/O), the Vulkan core tests
# (buffers, images, uploads and readback on lavapipe) and BoxRenderTest's four
# small renders (Box and BoxTextured through the whole renderer), then runs
# them. The CPU suites run with leak detection; the Vulkan ones with
# detect_leaks=0, because the Vulkan loader, the validation layer and Mesa are
# not built with ASan and keep allocations until exit.
# Any report fails the run (-fno-sanitize-recover=undefined, halt_on_error).
# tinygltf and stb_image are compiled in and instrumented (SkyglassTinyGltf.cmake).
# Called by tools/run-tests.sh; about 18 CPU-minutes of build, 2 minutes of tests.
set -euo pipefail
cd "$(dirname "$0")/.."
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/skyglass-runtime}"
export MESA_SHADER_CACHE_DIR="${MESA_SHADER_CACHE_DIR:-$HOME/.cache/skyglass-mesa}"
mkdir -p "$XDG_RUNTIME_DIR" "$MESA_SHADER_CACHE_DIR"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSKYGLASS_SANITIZE=ON \
  -DSKYGLASS_WERROR=ON >/dev/null
cmake --build build-asan -j"$(nproc)" --target \
  scene_tests scene_file_tests rendergraph_tests renderer_tests sun_tests io_tests core_tests render_tests
common="halt_on_error=1:abort_on_error=0:print_summary=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ASAN_OPTIONS="$common:detect_leaks=1" \
  ctest --test-dir build-asan --output-on-failure -j2 --timeout 600 -R '^(scene|scenes|rendergraph|renderer|sun|io)\.'
ASAN_OPTIONS="$common:detect_leaks=0" \
  ctest --test-dir build-asan --output-on-failure -j2 --timeout 600 -R '^(core\.|render\.BoxRenderTest\.)'
