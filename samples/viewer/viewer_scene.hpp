#pragma once
// What a sample shows of the Engine's loaded scene: its views to cycle through
// (Engine::views(): the scene file's, else the glTF cameras, else a framing
// view) and its size, which sets the camera speed; and the EngineOptions of a
// sample's technique.
#include "skyglass/engine.hpp"

#include <string>
#include <vector>

namespace skyglass::viewer {

struct ViewerScene {
  std::vector<SceneView> views;  ///< never empty once loaded
  float scale_m = 10.0f;         ///< size of the scene's bounds (camera speed)
};

/// The views and size of the scene `engine` has loaded.
ViewerScene viewer_scene(const Engine& engine);

/// The index of the view called `name` (empty: 0); throws std::runtime_error listing the names.
size_t find_view(const ViewerScene& s, const std::string& name);

/// EngineOptions::from_environment() with `technique` (a transparency_name), the
/// lighting and the size; throws std::runtime_error for an unknown technique.
EngineOptions viewer_engine_options(const std::string& technique, bool atmosphere, bool fast_luts, uint32_t width,
                                    uint32_t height);

}  // namespace skyglass::viewer
