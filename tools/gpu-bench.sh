#!/usr/bin/env bash
# Builds Skyglass and runs the benchmark set on a machine with a real GPU, so
# its figures can be compared with lavapipe's (docs/RESULTS.md). Writes the
# Markdown tables, CSVs, difference images and plots into OUT (default
# bench-gpu/). The device is the best Vulkan device (discrete first); pick
# another with SKYGLASS_DEVICE=<name substring>, e.g. SKYGLASS_DEVICE=llvmpipe
# for the lavapipe baseline on the same machine.
#
#   tools/gpu-bench.sh [OUT] [--quick]
#
# --quick: one view per scene and the small trade grid (a few minutes on lavapipe).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-bench-gpu}
quick=0
[ "${2:-}" = "--quick" ] || [ "${1:-}" = "--quick" ] && quick=1
[ "${1:-}" = "--quick" ] && out=bench-gpu
mkdir -p "$out"

bash tools/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j"$(nproc)" --target skyglass-bench skyglass-bench-scenes
unset SKYGLASS_VALIDATION  # timings with the validation layer are not representative

views=()
[ $quick = 1 ] && views=(--views front,windshield,forest_inside)
run() {
  local name=$1; shift
  echo "gpu-bench: $name" >&2
  local start=$(date +%s)
  build/skyglass-bench "$@" --csv "$out/$name.csv" | tee "$out/$name.md"
  echo "gpu-bench: $name took $(( $(date +%s) - start )) s" | tee -a "$out/$name.md" >&2
}
{ nvidia-smi --query-gpu=name,driver_version --format=csv,noheader 2>/dev/null || true; uptime; } > "$out/machine.txt"

for size in "1920 1080" "640 360"; do
  set -- $size
  run "frames_$1x$2" frames --width "$1" --height "$2" --warmup 3 --frames 20 --pass-frames 5 "${views[@]}"
done
run quality quality --width 1920 --height 1080 --lighting atmosphere --out-dir "$out/quality" "${views[@]}"
if [ $quick = 1 ]; then
  run trade trade --width 640 --height 360 --sizes half,default --orders 1,4 --formats fp16,fp32
else
  run trade trade --width 1920 --height 1080 --sizes half,default,double --orders 1,2,4,8 --formats fp16,fp32
fi
run precompute precompute

/usr/bin/python3 tools/plot_bench.py frames "$out/frames_1920x1080.csv" "$out/frames_1920x1080.png" --lighting atmosphere
/usr/bin/python3 tools/plot_bench.py trade "$out/trade.csv" "$out/trade.png"
echo "gpu-bench: results in $out/" >&2
