#include "samples/viewer/viewer_scene.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace skyglass::viewer {

ViewerScene viewer_scene(const Engine& engine) {
  ViewerScene s;
  s.views = engine.views();
  if (s.views.empty()) throw std::logic_error("viewer_scene: the engine has no scene loaded");
  if (const std::optional<Bounds> b = engine.scene_bounds()) {
    const double dx = b->max[0] - b->min[0], dy = b->max[1] - b->min[1], dz = b->max[2] - b->min[2];
    s.scale_m = std::max(1.0f, float(std::sqrt(dx * dx + dy * dy + dz * dz)));
  }
  return s;
}

size_t find_view(const ViewerScene& s, const std::string& name) {
  if (name.empty()) return 0;
  std::string known;
  for (size_t i = 0; i < s.views.size(); ++i) {
    if (s.views[i].name == name) return i;
    known += (known.empty() ? "" : ", ") + s.views[i].name;
  }
  throw std::runtime_error("--view '" + name + "': the scene has the views " + known);
}

EngineOptions viewer_engine_options(const std::string& technique, bool atmosphere, bool fast_luts, uint32_t width,
                                    uint32_t height) {
  const std::optional<Transparency> t = transparency_from_name(technique);
  if (!t) throw std::runtime_error("technique '" + technique + "' is not available in this build");
  EngineOptions options = EngineOptions::from_environment();
  options.width = width;
  options.height = height;
  options.transparency = *t;
  options.atmosphere.enabled = atmosphere;
  options.atmosphere.fast_luts = fast_luts;
  return options;
}

}  // namespace skyglass::viewer
