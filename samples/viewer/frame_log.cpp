#include "samples/viewer/frame_log.hpp"

#include "engine/io/io_error.hpp"

#include <cstdio>

namespace skyglass::viewer {
namespace {
std::string ms(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", v);
  return text;
}
}  // namespace

std::string readout(const FrameStats& stats) {
  std::string line = ms(stats.frame_ms) + " ms";
  for (const PassTime& p : stats.passes)
    if (p.wall_ms > 0.0) line += " | " + p.name + " " + ms(p.wall_ms);
  return line;
}

TimingCsv::TimingCsv(const std::filesystem::path& path) : path_(path), out_(path) {
  out_ << "frame,pass,wall_ms\n";
  if (!out_) throw io::IoError("cannot write " + path.string());
}

void TimingCsv::add(uint32_t frame, const FrameStats& stats, double present_ms) {
  for (const PassTime& p : stats.passes) out_ << frame << "," << p.name << "," << ms(p.wall_ms) << "\n";
  out_ << frame << ",frame," << ms(stats.frame_ms) << "\n";
  if (present_ms >= 0.0) out_ << frame << ",present," << ms(present_ms) << "\n";
  out_.flush();
  if (!out_) throw io::IoError("cannot write " + path_.string());
}

}  // namespace skyglass::viewer
