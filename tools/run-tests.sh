#!/usr/bin/env bash
# Quick start (2): install, build, and run the whole test suite (CTest).
# Every Vulkan test runs with the Khronos validation layer and synchronization
# validation on; a validation message fails the test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/skyglass-runtime}"
# Mesa's shader cache: llvmpipe JITs every pipeline at first use (25-90 ms each).
export MESA_SHADER_CACHE_DIR="${MESA_SHADER_CACHE_DIR:-$HOME/.cache/skyglass-mesa}"
mkdir -p "$XDG_RUNTIME_DIR" "$MESA_SHADER_CACHE_DIR"
# -LE soak: the soak test is long; run it with `ctest --test-dir build -L soak`.
ctest --test-dir build --output-on-failure -j2 --timeout 900 -LE soak
# The extremes matrices (atmosphere tables, lighting): configurations checked and
# bad values found, from the tests' own output (CTest keeps it in LastTest.log).
echo "== extremes matrices =="
grep -h "^extremes" build/Testing/Temporary/LastTest.log || { echo "no extremes report in the test log"; exit 1; }
# The fuzz targets, 60 s each from the committed seeds (clang build in build-fuzz/).
bash tools/run-fuzz.sh
# The CPU suites, the Vulkan core suite and four box renders under ASan + UBSan (build-asan/).
bash tools/run-sanitizers.sh
# The Release build (-O3, warnings as errors) and a find_package(Skyglass) consumer
# built against its install in Release, run on lavapipe (build-release/).
bash tools/build-release.sh
# The whole tree with clang 14 in Release, warnings as errors (build-clang/).
bash tools/build-clang.sh
