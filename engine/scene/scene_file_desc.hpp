// Private to skyglass_scene: a scene file parsed but not yet composed. The
// parser (scene_file_parse.cpp) checks types and shapes; the composer
// (scene_file_compose.cpp) resolves names, loads glTFs and expands instances.
#pragma once

#include "engine/scene/scene_file.hpp"

#include <glm/glm.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace skyglass::scene::file {

/// Replaces material fields of every primitive of an instance.
struct MaterialOverride {
  std::optional<glm::vec4> base_color;
  std::optional<AlphaMode> alpha_mode;
  std::optional<float> alpha_cutoff, metallic, roughness;
  std::optional<glm::vec3> emissive;
  std::optional<bool> double_sided, unlit;
};

/// One model or prefab placed with a transform.
struct Placement {
  std::string path;  ///< JSON path, for messages
  std::string name;
  std::string model, prefab;  ///< exactly one is set
  std::string material;       ///< override name, may be empty
  glm::mat4 transform{1.0f};
};

/// `count` copies of a model or prefab at seeded random positions in a box,
/// with random yaw and uniform scale.
struct InstanceSet {
  Placement what;  ///< transform: applied after the random one
  uint64_t count = 0;
  uint64_t seed = 1;
  glm::vec3 min{0.0f}, max{0.0f};
  glm::vec2 yaw_deg{0.0f, 360.0f};
  glm::vec2 scale{1.0f, 1.0f};
};

struct Description {
  std::string file;
  std::map<std::string, std::string> models;  ///< name -> glTF path as written
  std::map<std::string, std::string> model_paths;  ///< name -> JSON path of the entry
  std::map<std::string, MaterialOverride> materials;
  std::map<std::string, std::vector<Placement>> prefabs;
  std::map<std::string, std::string> prefab_paths;
  std::vector<Placement> instances;
  std::vector<InstanceSet> sets;
  std::vector<NamedView> views;
  SunSpec sun;
  std::map<std::string, double> atmosphere;
  std::optional<double> visibility_m, exposure_ev100;
  bool exposure_auto = false;
};

/// Parses the JSON text of a scene file; `file` names it in messages.
Description parse(const std::string& text, const std::string& file);

/// Loads the glTFs (relative to `base_dir`) and composes the scene.
SceneFile compose(const Description& d, const std::filesystem::path& base_dir);

}  // namespace skyglass::scene::file
