#pragma once
// A minimal glTF 2.0 writer for the generated assets: triangle meshes with
// positions, normals and UVs, metallic-roughness materials with an optional
// base-colour PNG, one node per mesh. Output is deterministic: the JSON is
// written with sorted keys and the buffer in insertion order.
#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace skyglass::scenegen {

struct MeshData {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs;
  std::vector<uint32_t> indices;
  /// Appends a quad (corners counter-clockwise seen from the front) with UVs 0..u_repeat, 0..v_repeat.
  void quad(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, float u_repeat = 1, float v_repeat = 1);
  /// Appends an axis-aligned box.
  void box(glm::vec3 min, glm::vec3 max);
};

struct MaterialDesc {
  std::string name;
  glm::vec4 base_color{1.0f};
  float metallic = 0.0f, roughness = 0.8f;
  std::string alpha_mode = "OPAQUE";  ///< OPAQUE, MASK or BLEND
  float alpha_cutoff = 0.5f;
  bool double_sided = false;
  int texture = -1;  ///< index into GltfWriter textures
};

struct TextureDesc {
  std::string file;  ///< PNG name next to the .gltf
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba8;
};

class GltfWriter {
 public:
  int add_texture(TextureDesc t);
  int add_material(const MaterialDesc& m);
  /// One primitive per (mesh, material) pair, all in one mesh on one node.
  void add_primitive(const MeshData& mesh, int material);
  /// Writes NAME.gltf, NAME.bin and the textures' PNGs into `dir`.
  void write(const std::filesystem::path& dir, const std::string& name) const;

 private:
  std::vector<TextureDesc> textures_;
  std::vector<MaterialDesc> materials_;
  std::vector<std::pair<MeshData, int>> primitives_;
};

}  // namespace skyglass::scenegen
