#pragma once
// `skyglass-bench precompute`: times the atmosphere precompute per step and in
// total for a matrix of order counts (1, 2, 4, 8, adaptive), table resolutions
// (half, default, double) and scattering formats (fp16, fp32), each case on a
// fresh executor (no cached node), after a warm-up that JITs every pipeline.
#include <string>
#include <vector>

namespace skyglass::bench {

std::string precompute_usage();
/// Returns the exit code: 0, or 3 when validation reported messages.
int run_precompute(const std::vector<std::string>& args);

}  // namespace skyglass::bench
