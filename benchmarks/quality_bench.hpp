#pragma once
// `skyglass-bench quality`: the paper's Table 1 with numbers. For each scene x
// view x technique, the frame's error against the `reference` technique (exact
// per-pixel sorted fp32 lists) of the same view: RMSE and max absolute error of
// the linear HDR radiance (absolute, and relative to the reference's RMS), PSNR
// of the renderer's own tonemapped 8-bit output (exposure, ACES fit, sRGB; see
// passes/tonemap_pass), and SSIM of that output (benchmarks/image_metrics).
// Writes the images and |difference| x gain as PNG.
#include <string>
#include <vector>

namespace skyglass::bench {

std::string quality_usage();
/// Returns the exit code: 0, or 3 when validation reported messages.
int run_quality(const std::vector<std::string>& args);

}  // namespace skyglass::bench
