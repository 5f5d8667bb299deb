#!/usr/bin/env bash
# The Release build (-O3, SKYGLASS_WERROR=ON) in build-release/, and a host
# project built against its install: the day-to-day build is RelWithDebInfo
# (-O2), and GCC warns about other things once -O3 inlines more, so CI builds
# this one too. Then tests/api/install_consumer_test.cmake (the CTest test
# api.install_and_consume) installs it into build-release/consumer-work/prefix,
# checks the exported target passes no compile options to its users, builds
# tests/api/consumer against it with find_package(Skyglass) in Release, and
# renders the Box with it (lavapipe in CI, validation on).
# Called by tools/run-tests.sh after the test suite; about 15 minutes of build
# on 2 cores. Expects the packages of tools/install-deps.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/skyglass-runtime}"
export MESA_SHADER_CACHE_DIR="${MESA_SHADER_CACHE_DIR:-$HOME/.cache/skyglass-mesa}"
mkdir -p "$XDG_RUNTIME_DIR" "$MESA_SHADER_CACHE_DIR"
cmake -S . -B build-release -G Ninja -DCMAKE_BUILD_TYPE=Release -DSKYGLASS_WERROR=ON >/dev/null
cmake --build build-release -j"$(nproc)"
# The consumer computes the atmosphere tables itself rather than reading a
# cache an earlier run left behind.
SKYGLASS_VALIDATION=1 SKYGLASS_LUT_CACHE=off cmake -DBUILD_DIR="$PWD/build-release" -DSOURCE_DIR="$PWD" \
  -DWORK_DIR="$PWD/build-release/consumer-work" -DSCENE="$PWD/assets/gltf/Box/glTF-Binary/Box.glb" \
  -P tests/api/install_consumer_test.cmake
echo "build-release: Release build and find_package(Skyglass) consumer OK"
