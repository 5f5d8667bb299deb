#include "tools/scenegen/gltf_writer.hpp"

#include "engine/io/png.hpp"

#include <nlohmann/json.hpp>

#include <cstring>
#include <fstream>
#include <stdexcept>

namespace skyglass::scenegen {

void MeshData::quad(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, float u_repeat, float v_repeat) {
  const auto base = static_cast<uint32_t>(positions.size());
  const glm::vec3 n = glm::normalize(glm::cross(b - a, d - a));
  positions.insert(positions.end(), {a, b, c, d});
  normals.insert(normals.end(), {n, n, n, n});
  // glTF UVs: v runs down the image, so the bottom edge (a, b) gets v = v_repeat.
  uvs.insert(uvs.end(), {{0, v_repeat}, {u_repeat, v_repeat}, {u_repeat, 0}, {0, 0}});
  indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

void MeshData::box(glm::vec3 lo, glm::vec3 hi) {
  const glm::vec3 p[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z},
                          {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
  quad(p[4], p[5], p[6], p[7]);  // +Z
  quad(p[1], p[0], p[3], p[2]);  // -Z
  quad(p[5], p[1], p[2], p[6]);  // +X
  quad(p[0], p[4], p[7], p[3]);  // -X
  quad(p[7], p[6], p[2], p[3]);  // +Y
  quad(p[0], p[1], p[5], p[4]);  // -Y
}

int GltfWriter::add_texture(TextureDesc t) {
  textures_.push_back(std::move(t));
  return static_cast<int>(textures_.size() - 1);
}

int GltfWriter::add_material(const MaterialDesc& m) {
  materials_.push_back(m);
  return static_cast<int>(materials_.size() - 1);
}

void GltfWriter::add_primitive(const MeshData& mesh, int material) { primitives_.emplace_back(mesh, material); }

void GltfWriter::write(const std::filesystem::path& dir, const std::string& name) const {
  using nlohmann::json;
  std::vector<uint8_t> bin;
  json views = json::array(), accessors = json::array(), prims = json::array();
  const auto add_view = [&](const void* data, size_t bytes, int target) {
    while (bin.size() % 4) bin.push_back(0);
    const size_t offset = bin.size();
    bin.resize(offset + bytes);
    std::memcpy(bin.data() + offset, data, bytes);
    views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}, {"target", target}});
    return static_cast<int>(views.size() - 1);
  };
  const auto add_accessor = [&](int view, int component, size_t count, const char* type) {
    accessors.push_back({{"bufferView", view}, {"componentType", component}, {"count", count}, {"type", type}});
    return static_cast<int>(accessors.size() - 1);
  };
  for (const auto& [mesh, material] : primitives_) {
    const size_t n = mesh.positions.size();
    const int pos = add_accessor(add_view(mesh.positions.data(), n * 12, 34962), 5126, n, "VEC3");
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& p : mesh.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    accessors[pos]["min"] = {lo.x, lo.y, lo.z};
    accessors[pos]["max"] = {hi.x, hi.y, hi.z};
    const int nrm = add_accessor(add_view(mesh.normals.data(), n * 12, 34962), 5126, n, "VEC3");
    const int uv = add_accessor(add_view(mesh.uvs.data(), n * 8, 34962), 5126, n, "VEC2");
    const int idx = add_accessor(add_view(mesh.indices.data(), mesh.indices.size() * 4, 34963), 5125,
                                 mesh.indices.size(), "SCALAR");
    prims.push_back({{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}}},
                     {"indices", idx},
                     {"material", material}});
  }
  json materials = json::array();
  for (const MaterialDesc& m : materials_) {
    json pbr = {{"baseColorFactor", {m.base_color.r, m.base_color.g, m.base_color.b, m.base_color.a}},
                {"metallicFactor", m.metallic},
                {"roughnessFactor", m.roughness}};
    if (m.texture >= 0) pbr["baseColorTexture"] = {{"index", m.texture}};
    json j = {{"name", m.name}, {"pbrMetallicRoughness", pbr}, {"alphaMode", m.alpha_mode}, {"doubleSided", m.double_sided}};
    if (m.alpha_mode == "MASK") j["alphaCutoff"] = m.alpha_cutoff;
    materials.push_back(j);
  }
  json images = json::array(), textures = json::array();
  for (size_t i = 0; i < textures_.size(); ++i) {
    images.push_back({{"uri", textures_[i].file}});
    textures.push_back({{"source", i}, {"sampler", 0}});
    io::write_png(dir / textures_[i].file, textures_[i].width, textures_[i].height, textures_[i].rgba8);
  }
  json doc = {{"asset", {{"version", "2.0"}, {"generator", "skyglass-scenegen"}}},
              {"scene", 0},
              {"scenes", {{{"nodes", {0}}}}},
              {"nodes", {{{"mesh", 0}, {"name", name}}}},
              {"meshes", {{{"name", name}, {"primitives", prims}}}},
              {"materials", materials},
              {"buffers", {{{"uri", name + ".bin"}, {"byteLength", bin.size()}}}},
              {"bufferViews", views},
              {"accessors", accessors}};
  if (!textures_.empty()) {
    doc["images"] = images;
    doc["textures"] = textures;
    doc["samplers"] = {{{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 10497}, {"wrapT", 10497}}};
  }
  std::ofstream(dir / (name + ".bin"), std::ios::binary)
      .write(reinterpret_cast<const char*>(bin.data()), static_cast<std::streamsize>(bin.size()));
  std::ofstream out(dir / (name + ".gltf"), std::ios::binary);
  out << doc.dump(1) << "\n";
  if (!out) throw std::runtime_error("cannot write " + (dir / (name + ".gltf")).string());
}

}  // namespace skyglass::scenegen
