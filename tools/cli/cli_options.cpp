#include "tools/cli/cli_options.hpp"

#include <charconv>
#include <cmath>

namespace skyglass::cli {
namespace {

uint32_t parse_uint(const std::string& flag, const std::string& value, uint32_t min, uint32_t max) {
  uint32_t v = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (ec != std::errc() || end != value.data() + value.size() || v < min || v > max)
    throw UsageError(flag + " expects an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                     "], got '" + value + "'");
  return v;
}

float parse_float(const std::string& flag, const std::string& value) {
  try {
    size_t used = 0;
    const float v = std::stof(value, &used);
    if (used != value.size() || !std::isfinite(v) || v <= 0.0f) throw std::invalid_argument(value);
    return v;
  } catch (const std::exception&) {
    throw UsageError(flag + " expects a positive number, got '" + value + "'");
  }
}

}  // namespace

std::string usage() {
  return "usage:\n"
         "  skyglass render --scene PATH.gltf|.glb --width W --height H --out FILE.exr [--png FILE.png]\n"
         "                  [--camera N] [--exposure E] [--timings [--frames N]]\n"
         "  skyglass graph  --scene PATH.gltf|.glb --dot FILE.dot [--width W --height H]\n"
         "environment: SKYGLASS_VALIDATION=1 (Khronos validation), SKYGLASS_DEVICE=<name substring>\n";
}

Options parse_options(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError("missing command (render or graph)");
  Options o;
  o.command = args[0];
  if (o.command != "render" && o.command != "graph") throw UsageError("unknown command '" + o.command + "'");
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& flag = args[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(flag + " needs a value");
      return args[++i];
    };
    // Upper bounds keep a typo from asking for an image no device can hold.
    if (flag == "--scene") o.scene = value();
    else if (flag == "--width") o.width = parse_uint(flag, value(), 1, 16384);
    else if (flag == "--height") o.height = parse_uint(flag, value(), 1, 16384);
    else if (flag == "--out" && o.command == "render") o.out_exr = value();
    else if (flag == "--png" && o.command == "render") o.out_png = value();
    else if (flag == "--dot" && o.command == "graph") o.out_dot = value();
    else if (flag == "--camera") o.camera = parse_uint(flag, value(), 0, 1u << 20);
    else if (flag == "--exposure") o.exposure = parse_float(flag, value());
    else if (flag == "--frames") o.frames = parse_uint(flag, value(), 1, 100000);
    else if (flag == "--timings") o.timings = true;
    else throw UsageError("unknown option '" + flag + "' for '" + o.command + "'");
  }
  if (o.scene.empty()) throw UsageError("--scene PATH is required");
  if (o.command == "render" && o.out_exr.empty()) throw UsageError("--out FILE.exr is required");
  if (o.command == "graph" && o.out_dot.empty()) throw UsageError("--dot FILE.dot is required");
  const auto ends_with = [](const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (!o.out_exr.empty() && !ends_with(o.out_exr, ".exr")) throw UsageError("--out must name a .exr file");
  if (!o.out_png.empty() && !ends_with(o.out_png, ".png")) throw UsageError("--png must name a .png file");
  return o;
}

}  // namespace skyglass::cli
