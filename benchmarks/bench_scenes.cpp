#include "benchmarks/bench_scenes.hpp"

#include "benchmarks/bench_common.hpp"

#include <algorithm>

namespace skyglass::bench {

std::filesystem::path default_scene_dir() { return std::filesystem::path(SKYGLASS_BINARY_DIR) / "scenes"; }

scene::SceneFile load_bench_scene(const std::filesystem::path& dir, const std::string& name) {
  const std::filesystem::path path = dir / (name + ".json");
  if (!std::filesystem::exists(path))
    throw UsageError("no scene file " + path.string() + " (generate the scenes with `skyglass-scenegen --out " +
                     dir.string() + "`, or pass --scene-dir)");
  return scene::load_scene_file(path);
}

std::vector<std::string> pick_views(const scene::SceneFile& file, const std::vector<std::string>& wanted) {
  const bool all = wanted.empty() || std::find(wanted.begin(), wanted.end(), "all") != wanted.end();
  std::vector<std::string> out;
  for (const scene::NamedView& v : file.views)
    if (all || std::find(wanted.begin(), wanted.end(), v.name) != wanted.end()) out.push_back(v.name);
  return out;
}

std::vector<SweepScene> load_sweep_scenes(const SceneSweep& sweep) {
  std::vector<SweepScene> out;
  std::string known;
  size_t views = 0;
  for (const std::string& name : sweep.scenes) {
    SweepScene s{name, sweep.scene_dir / (name + ".json"), load_bench_scene(sweep.scene_dir, name), {}};
    s.views = pick_views(s.file, sweep.views);
    for (const scene::NamedView& v : s.file.views) known += (known.empty() ? "" : ", ") + name + ":" + v.name;
    views += s.views.size();
    out.push_back(std::move(s));
  }
  if (views == 0) throw UsageError("--views names no view of the chosen scenes (their views: " + known + ")");
  return out;
}

FrameRequest view_request(const Engine& engine, const std::string& name, const Outputs& outputs) {
  for (const SceneView& v : engine.views())
    if (v.source == SceneView::Source::SceneFile && v.name == name) {
      FrameRequest r;
      r.pose = v.pose;
      r.vertical_fov_rad = v.vertical_fov_rad;
      r.near_m = v.near_m;
      r.far_m = v.far_m;
      r.outputs = outputs;
      return r;
    }
  throw UsageError("the loaded scene has no view '" + name + "'");
}

EngineOptions scene_engine_options(uint32_t width, uint32_t height, bool atmosphere) {
  EngineOptions o = EngineOptions::from_environment();
  o.verbose = false;  // the output header names the device
  o.width = width;
  o.height = height;
  o.atmosphere.enabled = atmosphere;
  return o;
}

}  // namespace skyglass::bench

namespace skyglass::bench {

const std::vector<std::string>& default_techniques() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Transparency t : transparency_techniques()) n.push_back(transparency_name(t));
    return n;
  }();
  return names;
}

void check_techniques(const std::vector<std::string>& names) {
  if (names.empty()) throw UsageError("--techniques needs at least one name");
  for (const std::string& n : names)
    if (!transparency_from_name(n)) throw UsageError("--techniques: unknown technique '" + n + "'");
}

const std::vector<std::string>& sky_paths() {
  static const std::vector<std::string> names = {"full", "fast"};
  return names;
}

EngineOptions with_variant(EngineOptions o, const std::string& technique, const std::string& sky_path) {
  const std::optional<Transparency> t = transparency_from_name(technique);
  if (!t) throw UsageError("unknown technique '" + technique + "'");
  o.transparency = *t;
  if (sky_path != "full" && sky_path != "fast")
    throw UsageError("unknown sky path '" + sky_path + "' (known: full, fast)");
  o.atmosphere.sky_path = sky_path == "fast" ? SkyPath::Fast : SkyPath::Full;
  return o;
}

}  // namespace skyglass::bench

namespace skyglass::bench {

bool SceneSweep::parse_flag(const std::string& flag, const std::function<const std::string&()>& value) {
  if (flag == "--width") width = to_uint(flag, value());
  else if (flag == "--height") height = to_uint(flag, value());
  else if (flag == "--scenes") scenes = split(value());
  else if (flag == "--views") views = split(value());
  else if (flag == "--techniques") techniques = split(value());
  else if (flag == "--sky-paths") sky_paths = split(value());
  else if (flag == "--scene-dir") scene_dir = value();
  else if (flag == "--csv") csv = value();
  else return false;
  return true;
}

void SceneSweep::check() const {
  check_techniques(techniques);
  check_values("--sky-paths", sky_paths, bench::sky_paths(), false);
  check_values("--scenes", scenes, {"village", "traffic", "teapots"}, false);
  if (width > 8192 || height > 8192) throw UsageError("--width/--height: at most 8192");
}

std::string SceneSweep::usage() {
  std::string techniques_list, paths;
  for (const std::string& t : default_techniques()) techniques_list += (techniques_list.empty() ? "" : ",") + t;
  for (const std::string& p : bench::sky_paths()) paths += (paths.empty() ? "" : ",") + p;
  return "  --width W --height H  image size (default 1920x1080)\n"
         "  --scenes LIST         village,traffic,teapots (default all three)\n"
         "  --views LIST          view names (default all; names of other scenes are skipped)\n"
         "  --techniques LIST     transparency techniques (default " + techniques_list + ")\n"
         "  --sky-paths LIST      per-frame sky paths of the atmosphere rows (default full; known " + paths + ")\n"
         "  --scene-dir DIR       the generated scene files (default " + default_scene_dir().string() + ")\n"
         "  --csv FILE            also write the table as CSV\n";
}

}  // namespace skyglass::bench
