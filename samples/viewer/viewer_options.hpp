#pragma once
// Command-line options of the transparency samples (skyglass-sample-<technique>),
// parsed apart from main() so every rejection names the argument at fault.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace skyglass::viewer {

/// Bad arguments: main prints the message and the usage, exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ViewerOptions {
  std::string technique;   ///< the transparency technique, fixed by the executable
  std::string scene;       ///< --scene PATH (.gltf, .glb or a scene file .json)
  std::string view;        ///< --view NAME: the first view shown (default the scene's first)
  uint32_t width = 960;    ///< --width (the window's initial size, or the headless frame size)
  uint32_t height = 540;   ///< --height
  uint32_t frames = 0;     ///< --frames N: stop after N frames (0 = until the window closes)
  std::string out;         ///< --out DIR: write frame PNGs and timings.csv there
  bool window = false;     ///< --window: open a window even with --out (what the Xvfb test runs)
  bool exr = false;        ///< --exr: also write each frame's linear HDR radiance as EXR
  bool atmosphere = true;  ///< --atmosphere on|off
  bool fast_luts = true;   ///< --lut-preset fast|default
  bool pass_times = true;  ///< --no-pass-times: one submit per frame (per-pass times read 0)
  /// --resize WxH: after the first frame the window resizes itself to W x H
  /// (exercises the swapchain recreation; the windowed smoke test uses it).
  uint32_t resize_width = 0, resize_height = 0;
  bool help = false;  ///< --help

  /// No window at all: --out without --window. Needs --frames.
  bool headless() const { return !out.empty() && !window; }
};

/// Parses argv without the program name. Throws UsageError.
ViewerOptions parse_viewer_options(const std::vector<std::string>& args, std::string technique,
                                   std::string default_scene);

/// The help text (flags and keys) for `program`.
std::string viewer_usage(const std::string& program);

}  // namespace skyglass::viewer
