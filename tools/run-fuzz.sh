#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) with clang into build-fuzz/ and
# runs each for SKYGLASS_FUZZ_SECONDS (default 60) from the committed seeds,
# both at once. A crash, leak, hang (>20 s per input) or allocation over
# 1 GiB fails the run; the input is written to build-fuzz/fuzz-artifacts/.
# Called by tools/run-tests.sh; run alone for a longer session, e.g.
#   SKYGLASS_FUZZ_SECONDS=600 bash tools/run-fuzz.sh
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${SKYGLASS_FUZZ_SECONDS:-60}"
CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSKYGLASS_FUZZ=ON -DSKYGLASS_BUILD_TESTS=OFF -DSKYGLASS_WERROR=ON -DSKYGLASS_FUZZ_SECONDS="$seconds" >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target fuzz_gltf fuzz_scene_file
ctest --test-dir build-fuzz -L fuzz --output-on-failure -j2 --timeout "$((seconds + 120))"
