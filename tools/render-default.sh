#!/usr/bin/env bash
# Quick start (1): install, build, and render the default scene to out/ (EXR + PNG).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/skyglass-runtime}"
mkdir -p "$XDG_RUNTIME_DIR" out
# A street-level view of the milk truck in late-afternoon sun (atmosphere on).
./build/skyglass render --scene assets/gltf/CesiumMilkTruck/glTF-Binary/CesiumMilkTruck.glb \
  --width 1280 --height 720 --eye 7,1.5,9 --look-at 0,1.6,0 --fov 60 \
  --sun-elevation 20 --sun-azimuth 300 --out out/default.exr --png out/default.png
