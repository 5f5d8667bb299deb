#include "samples/viewer/viewer_scene.hpp"

#include "engine/api/frame_request.hpp"
#include "engine/scene/view.hpp"
#include "passes/transparency/transparency.hpp"

#include <glm/glm.hpp>

#include <algorithm>
#include <stdexcept>

namespace skyglass::viewer {
namespace {

bool is_scene_file(const std::string& path) {
  return path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
}

}  // namespace

ViewerScene load_viewer_scene(const std::string& path) {
  ViewerScene s;
  if (is_scene_file(path)) {
    s.file = scene::load_scene_file(path);
  } else {
    s.file.source = path;
    s.file.scene = scene::load_gltf(path);
  }
  s.views = s.file.views;
  for (const scene::Camera& c : s.file.scene.cameras)
    s.views.push_back(scene::NamedView{c.name.empty() ? "camera " + std::to_string(s.views.size()) : c.name, c});
  if (s.views.empty()) s.views.push_back(scene::NamedView{"overview", scene::frame_bounds(s.file.scene.bounds)});
  const scene::Aabb& b = s.file.scene.bounds;
  if (!b.empty()) s.scale_m = std::max(1.0f, glm::length(b.max - b.min));
  return s;
}

size_t find_view(const ViewerScene& s, const std::string& name) {
  if (name.empty()) return 0;
  std::string known;
  for (size_t i = 0; i < s.views.size(); ++i) {
    if (s.views[i].name == name) return i;
    known += (known.empty() ? "" : ", ") + s.views[i].name;
  }
  throw std::runtime_error("--view '" + name + "': " + s.file.source + " has the views " + known);
}

renderer::FrameSettings base_settings(const ViewerScene& s, const std::string& technique, bool atmosphere,
                                      bool fast_luts, uint32_t width, uint32_t height) {
  const std::optional<skyglass::Transparency> t = passes::parse_technique(technique);
  if (!t) throw std::runtime_error("technique '" + technique + "' is not available in this build");
  EngineOptions options;
  options.width = width;
  options.height = height;
  options.atmosphere.enabled = atmosphere;
  options.atmosphere.fast_luts = fast_luts;
  renderer::FrameSettings settings = api::settings_of(FrameRequest{}, options, &s.file);
  settings.transparency.technique = *t;
  return settings;
}

}  // namespace skyglass::viewer
