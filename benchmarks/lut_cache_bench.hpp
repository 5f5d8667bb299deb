#pragma once
// `skyglass-bench lut-cache`: the whole-process wall clock of `skyglass render`
// with an empty LUT cache (cold: it precomputes and writes the tables) and with
// the tables on disk (warm), and of the same render without the atmosphere for
// scale (docs/lut-cache.md). Each cold run gets a fresh cache directory; the
// warm runs read the last cold run's.
#include <string>
#include <vector>

namespace skyglass::bench {

std::string lut_cache_usage();
/// Returns the exit code: 0, 1 when a render failed.
int run_lut_cache(const std::vector<std::string>& args);

}  // namespace skyglass::bench
