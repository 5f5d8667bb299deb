#pragma once
// Command-line parsing for the `skyglass` executable, separate from main() so
// tests can check every rejection without spawning a process.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace skyglass::cli {

/// Thrown for bad arguments; main() prints the message and the usage, exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Options {
  std::string command;           ///< "render" or "graph"
  std::string scene;             ///< --scene PATH.gltf|.glb
  uint32_t width = 1280;         ///< --width
  uint32_t height = 720;         ///< --height
  std::string out_exr;           ///< --out FILE.exr (render)
  std::string out_png;           ///< --png FILE.png (render, optional)
  std::string out_dot;           ///< --dot FILE.dot (graph)
  std::optional<uint32_t> camera;  ///< --camera N (glTF camera index)
  bool timings = false;          ///< --timings: per-pass wall-clock times
  uint32_t frames = 1;           ///< --frames N: timed frames after one warm-up (with --timings)
  float exposure = 1.0f;         ///< --exposure E
};

/// Parses argv (without the program name). Throws UsageError with a message
/// that names the offending argument.
Options parse_options(const std::vector<std::string>& args);

/// The help text.
std::string usage();

}  // namespace skyglass::cli
