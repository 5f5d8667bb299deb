#!/usr/bin/env bash
# Installs the Debian packages (idempotent) and builds Skyglass into build/,
# warnings as errors (SKYGLASS_WERROR=ON, as in every build CI makes).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSKYGLASS_WERROR=ON
cmake --build build -j"$(nproc)"
