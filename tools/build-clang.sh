#!/usr/bin/env bash
# The whole tree with clang 14 in Release, warnings as errors, in build-clang/:
# every standard build type must build with GCC 12 and with clang, and clang
# warns about things GCC does not. Built only; the tests run in the GCC builds.
# Called by tools/run-tests.sh; about 10 minutes of build on 2 cores. Expects
# the packages of tools/install-deps.sh (clang-14 comes with the fuzz targets').
set -euo pipefail
cd "$(dirname "$0")/.."
CC=clang-14 CXX=clang++-14 cmake -S . -B build-clang -G Ninja -DCMAKE_BUILD_TYPE=Release -DSKYGLASS_WERROR=ON >/dev/null
cmake --build build-clang -j"$(nproc)"
echo "build-clang: clang 14 Release build OK"
