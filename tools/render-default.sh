#!/usr/bin/env bash
# Quick start (1): install, build, and render the default scene to out/ (EXR + PNG).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/skyglass-runtime}"
mkdir -p "$XDG_RUNTIME_DIR" out
./build/skyglass render --scene assets/gltf/CesiumMilkTruck/glTF-Binary/CesiumMilkTruck.glb \
  --width 1280 --height 720 --out out/default.exr --png out/default.png
