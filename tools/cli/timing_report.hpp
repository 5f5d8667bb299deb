#pragma once
// Collects per-pass wall-clock and CPU times over several frames and prints medians.
#include "skyglass/types.hpp"

#include <map>
#include <string>
#include <vector>

namespace skyglass::cli {

class TimingReport {
 public:
  void add(const FrameStats& stats);
  /// A table: pass, median wall ms, min, max, median process CPU ms while it ran and
  /// median CPU ms of its command recording; then the frame time and memory.
  std::string format(uint32_t width, uint32_t height) const;

 private:
  std::vector<std::string> order_;
  std::map<std::string, std::vector<double>> pass_ms_;
  std::map<std::string, std::vector<double>> pass_cpu_ms_;
  std::map<std::string, std::vector<double>> pass_record_ms_;
  std::vector<double> frame_ms_;
  uint64_t transient_bytes_ = 0;
};

double median(std::vector<double> v);

}  // namespace skyglass::cli
