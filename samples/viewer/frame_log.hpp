#pragma once
// What a sample reports about its frames: a one-line readout of the frame time
// and each pass's time (console and window title), and the per-frame timing
// CSV that --out writes (one row per pass per frame, plus the frame's total).
#include "skyglass/types.hpp"

#include <filesystem>
#include <fstream>
#include <string>

namespace skyglass::viewer {

/// "12.3 ms | gbuffer 2.1 | deferred_lighting 1.0 | ..." (pass times only when measured).
std::string readout(const FrameStats& stats);

/// timings.csv: frame,pass,wall_ms; the pass "frame" is the whole frame
/// (record + submit + wait), "present" the copy into the window.
class TimingCsv {
 public:
  /// Creates `path` with its header; throws io::IoError naming it.
  explicit TimingCsv(const std::filesystem::path& path);
  void add(uint32_t frame, const FrameStats& stats, double present_ms = -1.0);

 private:
  std::filesystem::path path_;
  std::ofstream out_;
};

}  // namespace skyglass::viewer
