#pragma once
// `skyglass-bench trade`: the atmosphere's speed/accuracy trade table. For each
// LUT setting of a matrix (table resolution x scattering orders x fp16/fp32,
// x per-frame sky path): precompute time, per-frame lighting time, table
// memory, and the error against the finest setting of the matrix: the relative
// error of sky luminance on a fixed grid of view/sun directions (the
// renderer's own shader functions, passes/atmosphere/sky_query_node) and the
// image RMSE of two views of a scene.
#include <string>
#include <vector>

namespace skyglass::bench {

std::string trade_usage();
/// Returns the exit code: 0, or 3 when validation reported messages.
int run_trade(const std::vector<std::string>& args);

}  // namespace skyglass::bench
