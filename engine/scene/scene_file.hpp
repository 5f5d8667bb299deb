// Scene files: a JSON description of a test rig's world (docs/scene-file.md,
// schema assets/scenes/scene.schema.json). It places glTF models (single
// instances, prefabs made of several models, and seeded random instance
// sets), names camera views, and carries the sun, atmosphere overrides,
// visibility and exposure for the lighting passes. load_scene_file() composes
// every referenced glTF into one scene::Scene: each file is loaded once and
// its arrays are appended with index offsets; instances only add draws.
#pragma once

#include "engine/scene/camera.hpp"
#include "engine/scene/scene.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace skyglass::scene {

/// A named camera view of a scene file.
struct NamedView {
  std::string name;
  Camera camera;  ///< perspective; world set from position + look-at or orientation
};

/// The sun, as the file gives it: a direction, or a date, time and place
/// (stored as given; the lighting issue turns it into a direction).
struct SunSpec {
  std::optional<glm::vec3> direction;  ///< unit vector towards the sun (world, +Y up)
  std::string date;                    ///< "YYYY-MM-DD"
  std::string time;                    ///< "HH:MM" or "HH:MM:SS", local time
  double utc_offset_hours = 0.0;
  double latitude_deg = 0.0, longitude_deg = 0.0;
  bool has_date_time() const { return !date.empty(); }
};

/// One scene-file object (a model instance, expanded) and the draws it owns:
/// Scene::draws[first_draw, first_draw + draw_count).
struct SceneObject {
  std::string name;
  uint32_t first_draw = 0;
  uint32_t draw_count = 0;
};

struct SceneFile {
  std::string source;
  Scene scene;                          ///< every instance composed; cameras empty
  std::vector<NamedView> views;
  std::vector<SceneObject> objects;     ///< in file order
  SunSpec sun;
  std::map<std::string, double> atmosphere;  ///< overrides by name, e.g. "mie_scattering_scale"
  std::optional<double> visibility_m;   ///< meteorological visibility
  std::optional<double> exposure_ev100; ///< "exposure": EV100 ...
  bool exposure_auto = false;           ///< ... or "auto"
  /// The view called `name`; throws SceneError listing the names otherwise.
  const NamedView& view(const std::string& name) const;
};

/// Limits that keep a typo from asking for a scene no machine can hold.
constexpr uint64_t k_max_set_count = 100000;      ///< instances in one instance set
constexpr uint64_t k_max_scene_objects = 1000000; ///< objects after expansion
constexpr uint64_t k_max_scene_draws = 4000000;   ///< draws after expansion

/// Reads and composes a scene file. glTF paths are relative to the file.
/// Throws SceneError "<file>: <JSON path>: <what>" for malformed files
/// (wrong types, unknown members, unknown model/prefab/material names,
/// missing glTF files, cyclic prefabs, counts over the limits above).
SceneFile load_scene_file(const std::filesystem::path& path);

}  // namespace skyglass::scene
