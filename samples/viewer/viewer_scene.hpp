#pragma once
// What a sample shows: the scene (a glTF file or a scene file), its views to
// cycle through, and the frame settings the scene file implies (sun,
// atmosphere overrides, visibility, exposure), resolved by the public API's
// own rules (engine/api/frame_request) so the samples light a scene as a rig
// embedding the engine would.
#include "engine/renderer/renderer.hpp"
#include "engine/scene/scene_file.hpp"

#include <string>
#include <vector>

namespace skyglass::viewer {

struct ViewerScene {
  scene::SceneFile file;                ///< a glTF file becomes a scene file without views
  std::vector<scene::NamedView> views;  ///< the file's views, else the glTF cameras, else a framing view
  float scale_m = 10.0f;                ///< size of the scene's bounds (camera speed)
};

/// Loads `path`; throws the loader's error (SceneError, IoError) naming the file.
ViewerScene load_viewer_scene(const std::string& path);

/// The index of the view called `name` (empty: 0); throws std::runtime_error listing the names.
size_t find_view(const ViewerScene& s, const std::string& name);

/// The frame settings for `technique` (a parse_technique name) at width x height;
/// throws std::runtime_error for a technique this build lacks.
renderer::FrameSettings base_settings(const ViewerScene& s, const std::string& technique, bool atmosphere,
                                      bool fast_luts, uint32_t width, uint32_t height);

}  // namespace skyglass::viewer
