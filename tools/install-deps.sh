#!/usr/bin/env bash
# Installs every Debian 12 package Skyglass builds, tests and renders with.
# Idempotent: packages already present are skipped by apt-get, and the package
# index is refreshed only when something is missing.
# clang-14 + libclang-rt-14-dev: the libFuzzer targets (tools/run-fuzz.sh);
# libFuzzer's runtime is only a Recommends of clang-14, so it is named here.
# xauth: xvfb-run (the windowed sample tests) needs it, and it is only a
# Recommends of xvfb.
# python3-matplotlib: tools/plot_bench.py draws the benchmark plots of docs/RESULTS.md
# (Debian's /usr/bin/python3, where the package installs).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  glslang-tools glslang-dev spirv-tools
  libglm-dev libtinygltf-dev libopenexr-dev libglfw3-dev libstb-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  graphviz xvfb xauth python3-matplotlib
  clang-14 libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
