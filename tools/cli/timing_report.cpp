#include "tools/cli/timing_report.hpp"

#include <algorithm>
#include <cstdio>

namespace skyglass::cli {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void TimingReport::add(const FrameStats& stats) {
  for (const PassTime& p : stats.passes) {
    if (!pass_ms_.count(p.name)) order_.push_back(p.name);
    pass_ms_[p.name].push_back(p.wall_ms);
    pass_cpu_ms_[p.name].push_back(p.cpu_ms);
    pass_record_ms_[p.name].push_back(p.record_cpu_ms);
  }
  frame_ms_.push_back(stats.frame_ms);
  transient_bytes_ = stats.transient_bytes;
}

std::string TimingReport::format(uint32_t width, uint32_t height) const {
  std::string out;
  char line[200];
  std::snprintf(line, sizeof line, "timings at %ux%u over %zu frame(s), wall clock per pass (ms):\n", width, height,
                frame_ms_.size());
  out += line;
  std::snprintf(line, sizeof line, "  %-34s %10s %10s %10s %10s %10s\n", "pass", "median", "min", "max", "cpu",
                "record");
  out += line;
  for (const std::string& name : order_) {
    const std::vector<double>& v = pass_ms_.at(name);
    std::snprintf(line, sizeof line, "  %-34s %10.3f %10.3f %10.3f %10.3f %10.3f\n", name.c_str(), median(v),
                  *std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end()),
                  median(pass_cpu_ms_.at(name)), median(pass_record_ms_.at(name)));
    out += line;
  }
  std::snprintf(line, sizeof line, "  %-34s %10.3f %10.3f %10.3f\n", "frame", median(frame_ms_),
                *std::min_element(frame_ms_.begin(), frame_ms_.end()), *std::max_element(frame_ms_.begin(), frame_ms_.end()));
  out += line;
  std::snprintf(line, sizeof line, "  transient memory: %.1f MiB\n", double(transient_bytes_) / (1024.0 * 1024.0));
  out += line;
  return out;
}

}  // namespace skyglass::cli
