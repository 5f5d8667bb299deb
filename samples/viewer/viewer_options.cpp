#include "samples/viewer/viewer_options.hpp"

#include <charconv>

namespace skyglass::viewer {
namespace {

uint32_t parse_count(const std::string& flag, const std::string& text, uint32_t min, uint32_t max) {
  uint32_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || v < min || v > max)
    throw UsageError(flag + " takes a whole number from " + std::to_string(min) + " to " + std::to_string(max) +
                     ", not '" + text + "'");
  return v;
}

bool parse_on_off(const std::string& flag, const std::string& text) {
  if (text == "on") return true;
  if (text == "off") return false;
  throw UsageError(flag + " takes on or off, not '" + text + "'");
}

}  // namespace

ViewerOptions parse_viewer_options(const std::vector<std::string>& args, std::string technique,
                                   std::string default_scene) {
  ViewerOptions o;
  o.technique = std::move(technique);
  o.scene = std::move(default_scene);
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (a == "--scene") {
      o.scene = value();
    } else if (a == "--view") {
      o.view = value();
    } else if (a == "--width") {
      o.width = parse_count(a, value(), 16, 8192);
    } else if (a == "--height") {
      o.height = parse_count(a, value(), 16, 8192);
    } else if (a == "--frames") {
      o.frames = parse_count(a, value(), 1, 1000000);
    } else if (a == "--out") {
      o.out = value();
    } else if (a == "--window") {
      o.window = true;
    } else if (a == "--exr") {
      o.exr = true;
    } else if (a == "--atmosphere") {
      o.atmosphere = parse_on_off(a, value());
    } else if (a == "--lut-preset") {
      const std::string& p = value();
      if (p != "fast" && p != "default") throw UsageError("--lut-preset takes fast or default, not '" + p + "'");
      o.fast_luts = p == "fast";
    } else if (a == "--resize") {
      const std::string& size = value();
      const size_t x = size.find('x');
      if (x == std::string::npos) throw UsageError("--resize takes WxH, e.g. 640x360, not '" + size + "'");
      o.resize_width = parse_count(a, size.substr(0, x), 16, 8192);
      o.resize_height = parse_count(a, size.substr(x + 1), 16, 8192);
    } else if (a == "--no-pass-times") {
      o.pass_times = false;
    } else {
      throw UsageError("unknown argument '" + a + "'");
    }
  }
  if (o.headless() && o.frames == 0) throw UsageError("--out without a window needs --frames N");
  if (o.exr && o.out.empty()) throw UsageError("--exr needs --out DIR");
  if (o.resize_width > 0 && o.headless()) throw UsageError("--resize needs a window (without --out, or with --window)");
  return o;
}

std::string viewer_usage(const std::string& program) {
  return "usage: " + program +
         " [--scene PATH] [--view NAME] [--width W] [--height H] [--frames N]\n"
         "       [--out DIR [--window] [--exr]] [--atmosphere on|off] [--lut-preset fast|default] [--no-pass-times]\n"
         "       [--resize WxH]\n"
         "  Without --out: a window until it closes (or N frames). With --frames N --out DIR: no window,\n"
         "  N frames written as DIR/frame_NNNN.png (+ .exr) and DIR/timings.csv. --window --out DIR: a window,\n"
         "  and the PNGs are read back from the presented swapchain images. --resize WxH: the window resizes\n"
         "  itself after the first frame (a test of swapchain recreation).\n"
         "keys: W/A/S/D move, Q/E down/up, Shift faster, left mouse drag look, scroll speed,\n"
         "      arrows move the sun (left/right azimuth, up/down elevation), V / Shift+V next/previous view,\n"
         "      1-9 view by number, P per-pass times on/off, Esc quit\n";
}

}  // namespace skyglass::viewer
