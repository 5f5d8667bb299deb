#include "engine/scene/gltf_export.hpp"

#include <glm/common.hpp>
#include <nlohmann/json.hpp>

#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace skyglass::scene {
namespace {

using nlohmann::json;

std::string base64(const std::vector<uint8_t>& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t b0 = bytes[i], b1 = i + 1 < bytes.size() ? bytes[i + 1] : 0,
                   b2 = i + 2 < bytes.size() ? bytes[i + 2] : 0;
    const uint32_t n = (b0 << 16) | (b1 << 8) | b2;
    out += k[(n >> 18) & 63];
    out += k[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? k[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? k[n & 63] : '=';
  }
  return out;
}

template <typename T>
size_t append(std::vector<uint8_t>& buffer, const T* data, size_t count) {
  const size_t offset = buffer.size();
  buffer.resize(offset + sizeof(T) * count);
  std::memcpy(buffer.data() + offset, data, sizeof(T) * count);
  return offset;
}

bool has_texture(const Material& m) {
  return m.base_color_texture.image >= 0 || m.metallic_roughness_texture.image >= 0 || m.normal_texture.image >= 0 ||
         m.occlusion_texture.image >= 0 || m.emissive_texture.image >= 0;
}

}  // namespace

void write_untextured_gltf(const Scene& scene, const std::filesystem::path& path) {
  for (const Material& m : scene.materials)
    if (has_texture(m))
      throw std::invalid_argument("write_untextured_gltf: material '" + m.name + "' has a texture (not written)");

  json doc;
  doc["asset"] = {{"version", "2.0"}, {"generator", "Skyglass write_untextured_gltf"}};
  bool unlit = false;
  json materials = json::array();
  for (const Material& m : scene.materials) {
    const glm::vec4& c = m.base_color_factor;
    json mat = {{"name", m.name},
                {"pbrMetallicRoughness",
                 {{"baseColorFactor", {c.r, c.g, c.b, c.a}},
                  {"metallicFactor", m.metallic_factor},
                  {"roughnessFactor", m.roughness_factor}}},
                {"emissiveFactor", {m.emissive_factor.r, m.emissive_factor.g, m.emissive_factor.b}},
                {"alphaMode", m.alpha_mode == AlphaMode::Blend  ? "BLEND"
                              : m.alpha_mode == AlphaMode::Mask ? "MASK"
                                                                : "OPAQUE"},
                {"alphaCutoff", m.alpha_cutoff},
                {"doubleSided", m.double_sided}};
    if (m.unlit) {
      mat["extensions"] = {{"KHR_materials_unlit", json::object()}};
      unlit = true;
    }
    materials.push_back(mat);
  }
  if (unlit) doc["extensionsUsed"] = {"KHR_materials_unlit"};

  std::vector<uint8_t> buffer;
  json views = json::array(), accessors = json::array(), meshes = json::array();
  for (const Primitive& p : scene.primitives) {
    if (p.vertex_offset < 0 || size_t(p.vertex_offset) + p.vertex_count > scene.vertices.size() ||
        size_t(p.first_index) + p.index_count > scene.indices.size())
      throw std::invalid_argument("write_untextured_gltf: a primitive's range lies outside the scene's arrays");
    std::vector<glm::vec3> positions, normals;
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (uint32_t v = 0; v < p.vertex_count; ++v) {
      const Vertex& vertex = scene.vertices[size_t(p.vertex_offset) + v];
      positions.push_back(vertex.position);
      normals.push_back(vertex.normal);
      lo = glm::min(lo, vertex.position);
      hi = glm::max(hi, vertex.position);
    }
    const auto add = [&](size_t offset, size_t bytes, uint32_t target, uint32_t component, size_t count,
                         const char* type) {
      views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}, {"target", target}});
      accessors.push_back(
          {{"bufferView", views.size() - 1}, {"componentType", component}, {"count", count}, {"type", type}});
      return accessors.size() - 1;
    };
    const size_t position = add(append(buffer, positions.data(), positions.size()), positions.size() * 12, 34962, 5126,
                                positions.size(), "VEC3");
    accessors[position]["min"] = {lo.x, lo.y, lo.z};
    accessors[position]["max"] = {hi.x, hi.y, hi.z};
    const size_t normal =
        add(append(buffer, normals.data(), normals.size()), normals.size() * 12, 34962, 5126, normals.size(), "VEC3");
    const size_t indices = add(append(buffer, scene.indices.data() + p.first_index, p.index_count),
                               size_t(p.index_count) * 4, 34963, 5125, p.index_count, "SCALAR");
    json primitive = json::object();
    primitive["attributes"] = {{"POSITION", position}, {"NORMAL", normal}};
    primitive["indices"] = indices;
    primitive["material"] = p.material;
    json mesh = json::object();
    mesh["primitives"] = json::array({primitive});
    meshes.push_back(mesh);
  }
  json nodes = json::array(), roots = json::array();
  for (const Draw& d : scene.draws) {
    json matrix = json::array();
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) matrix.push_back(d.world[c][r]);
    nodes.push_back({{"mesh", d.primitive}, {"matrix", matrix}});
    roots.push_back(nodes.size() - 1);
  }
  doc["materials"] = materials;
  doc["meshes"] = meshes;
  doc["nodes"] = nodes;
  doc["scenes"] = {{{"nodes", roots}}};
  doc["scene"] = 0;
  doc["accessors"] = accessors;
  doc["bufferViews"] = views;
  doc["buffers"] = {{{"byteLength", buffer.size()}, {"uri", "data:application/octet-stream;base64," + base64(buffer)}}};

  std::ofstream out(path, std::ios::binary);
  out << doc.dump();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace skyglass::scene
