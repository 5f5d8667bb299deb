#pragma once
// The benchmark scenes: the generated scene files (village, traffic, teapots,
// written by skyglass-scenegen into the build's scenes/ folder) with their named
// views, and the EngineOptions and FrameRequests the scene benchmarks render
// them with through the public skyglass::Engine (so the scene file's sun,
// exposure and atmosphere apply as they do for a rig).
#include "engine/scene/scene_file.hpp"
#include "skyglass/engine.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace skyglass::bench {

/// The scene folder used when --scene-dir is not given (the build's scenes/).
std::filesystem::path default_scene_dir();

/// Loads DIR/NAME.json; a missing file is an error that says how to generate it.
scene::SceneFile load_bench_scene(const std::filesystem::path& dir, const std::string& name);

/// The views of `file` named in `wanted` (all views when empty or "all"), in the
/// file's order; names of other scenes are skipped, so one --views list can
/// cover several scenes.
std::vector<std::string> pick_views(const scene::SceneFile& file, const std::vector<std::string>& wanted);

/// The request of the scene-file view `name` of the scene `engine` has loaded;
/// `outputs` says which images come back.
FrameRequest view_request(const Engine& engine, const std::string& name, const Outputs& outputs);

/// The environment's EngineOptions (device, validation, LUT cache) at width x
/// height, with or without the atmosphere (fast LUT preset, as the API's default).
EngineOptions scene_engine_options(uint32_t width, uint32_t height, bool atmosphere);

}  // namespace skyglass::bench

namespace skyglass::bench {

/// The transparency techniques the benchmarks sweep by default: every one the
/// engine has (skyglass::transparency_techniques()), by transparency_name().
const std::vector<std::string>& default_techniques();
/// UsageError unless transparency_from_name() knows every name.
void check_techniques(const std::vector<std::string>& names);
/// The per-frame sky paths the benchmarks know (full, fast); a new path is one
/// more name here and its case in with_variant().
const std::vector<std::string>& sky_paths();
/// `o` with technique `technique` (a transparency_name) and sky path `sky_path`.
EngineOptions with_variant(EngineOptions o, const std::string& technique, const std::string& sky_path);

}  // namespace skyglass::bench

namespace skyglass::bench {

/// The flags every scene benchmark reads: resolution, scenes, views, techniques,
/// sky paths, the scene folder and the CSV path.
struct SceneSweep {
  uint32_t width = 1920, height = 1080;
  std::vector<std::string> scenes{"village", "traffic", "teapots"};
  std::vector<std::string> views;  ///< empty: every view
  std::vector<std::string> techniques = default_techniques();
  std::vector<std::string> sky_paths = {"full"};  // --sky-paths full,fast adds the fast path
  std::filesystem::path scene_dir = default_scene_dir();
  std::string csv;

  /// Consumes one of the flags above (reading its value with `value`); false otherwise.
  bool parse_flag(const std::string& flag, const std::function<const std::string&()>& value);
  /// UsageError for an unknown technique or sky path.
  void check() const;
  static std::string usage();
};

}  // namespace skyglass::bench

namespace skyglass::bench {

struct SweepScene {
  std::string name;
  std::filesystem::path path;  ///< the scene file, for Engine::load_scene
  scene::SceneFile file;
  std::vector<std::string> views;  ///< the views to run, empty when --views names none of this scene's
};

/// The sweep's scenes with their views; UsageError when no view at all was picked.
std::vector<SweepScene> load_sweep_scenes(const SceneSweep& sweep);

}  // namespace skyglass::bench
