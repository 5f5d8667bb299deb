#pragma once
// `skyglass-bench frames`: the paper's Fig. 7 on Skyglass's scenes. For each
// scene x view x transparency technique x sky path, plain deferred lighting and
// atmospheric lighting: warm-up frames, then timed frames (wall clock of
// render() until the frame is in host memory), reported as average / min / max
// frame time and fps, the ratio atmosphere / plain of the view, and the median
// wall-clock time of every pass (separate frames with one submit per pass).
#include <string>
#include <vector>

namespace skyglass::bench {

std::string frames_usage();
/// Returns the exit code: 0, or 3 when validation reported messages.
int run_frames(const std::vector<std::string>& args);

}  // namespace skyglass::bench
