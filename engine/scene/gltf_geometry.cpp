// glTF meshes -> Scene::vertices / indices / primitives. Every primitive
// becomes an indexed triangle list with its own vertex range, so the renderer
// needs one vertex format and one draw call shape.
#include "engine/scene/gltf_accessor.hpp"

#include <cmath>
#include <limits>

namespace skyglass::scene::gltf {
namespace {

const char* mode_name(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS: return "POINTS";
    case TINYGLTF_MODE_LINE: return "LINES";
    case TINYGLTF_MODE_LINE_LOOP: return "LINE_LOOP";
    case TINYGLTF_MODE_LINE_STRIP: return "LINE_STRIP";
    case TINYGLTF_MODE_TRIANGLE_STRIP: return "TRIANGLE_STRIP";
    case TINYGLTF_MODE_TRIANGLE_FAN: return "TRIANGLE_FAN";
    default: return "unknown";
  }
}

int attribute(const tinygltf::Primitive& p, const char* name) {
  const auto it = p.attributes.find(name);
  return it == p.attributes.end() ? -1 : it->second;
}

glm::vec3 vec3_at(const AccessorData& a, std::size_t i) {
  return {static_cast<float>(a.values[3 * i]), static_cast<float>(a.values[3 * i + 1]),
          static_cast<float>(a.values[3 * i + 2])};
}

// The unit normal of a counter-clockwise triangle; +Z for a degenerate one so
// the shading stays finite.
glm::vec3 face_normal(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 n = glm::cross(b - a, c - a);
  const float len = glm::length(n);
  return len > 0.0f && std::isfinite(len) ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
}

bool all_finite(const AccessorData& a) {
  for (double v : a.values)
    if (!std::isfinite(v) || std::abs(v) > static_cast<double>(std::numeric_limits<float>::max())) return false;
  return true;
}

// Normals the shaders can normalize: finite and not zero.
bool usable_normals(const AccessorData& normals) {
  if (!all_finite(normals)) return false;
  for (std::size_t i = 0; i < normals.count; ++i)
    if (!(glm::length(vec3_at(normals, i)) > 0.0f)) return false;
  return true;
}

// Triangles of exactly zero area (a repeated corner, or three corners on a
// line) cover no pixel and have no normal, so flat normals and tangents must
// not come from them. They are removed without a warning: real exports have
// them (Kenney's buildings, a dozen per mesh) and nothing visible is lost.
// Returns how many were removed.
std::size_t drop_zero_area_triangles(const AccessorData& positions, std::vector<uint32_t>& indices) {
  std::size_t kept = 0;
  for (std::size_t t = 0; t < indices.size(); t += 3) {
    const glm::vec3 a = vec3_at(positions, indices[t]), b = vec3_at(positions, indices[t + 1]),
                    c = vec3_at(positions, indices[t + 2]);
    if (glm::cross(b - a, c - a) == glm::vec3(0.0f)) continue;
    for (std::size_t k = 0; k < 3; ++k) indices[kept + k] = indices[t + k];
    kept += 3;
  }
  const std::size_t dropped = (indices.size() - kept) / 3;
  indices.resize(kept);
  return dropped;
}

// Returns the index of the new Scene::primitives entry, or -1 when the
// primitive is skipped (with a warning).
int64_t convert_primitive(const Context& ctx, const tinygltf::Primitive& src, uint32_t material,
                          const std::string& who, Scene& out) {
  const int mode = src.mode < 0 ? TINYGLTF_MODE_TRIANGLES : src.mode;
  if (mode != TINYGLTF_MODE_TRIANGLES) {
    ctx.warn(who + " has mode " + mode_name(mode) + "; only TRIANGLES is drawn, so it was skipped");
    return -1;
  }
  const int position_index = attribute(src, "POSITION");
  if (position_index < 0) {
    ctx.warn(who + " has no POSITION attribute (the spec says to skip it), so it was skipped");
    return -1;
  }
  if (!src.targets.empty()) ctx.warn(who + " has morph targets; they are ignored (base shape drawn)");

  const AccessorData positions = read_accessor(ctx, position_index, 3, who + " POSITION");
  const std::size_t n = positions.count;
  for (double v : positions.values)
    if (!std::isfinite(v) || std::abs(v) > static_cast<double>(std::numeric_limits<float>::max()))
      ctx.fail(who + " POSITION has a non-finite value: the file is corrupt; re-export it");

  AccessorData normals;
  if (const int i = attribute(src, "NORMAL"); i >= 0) {
    normals = read_accessor(ctx, i, 3, who + " NORMAL");
    if (normals.count != n)
      ctx.fail(who + " NORMAL has " + std::to_string(normals.count) + " elements but POSITION has " +
               std::to_string(n));
    if (!usable_normals(normals)) {
      ctx.warn(who + " NORMAL has a non-finite or zero-length normal; flat normals are generated instead");
      normals = AccessorData{};
    }
  }
  // Optional per-vertex attributes; each must match POSITION's count.
  auto optional_attribute = [&](const char* name, int components) {
    AccessorData data;
    if (const int i = attribute(src, name); i >= 0) {
      data = read_accessor(ctx, i, components, who + " " + name);
      if (data.count != n)
        ctx.fail(who + " " + name + " has " + std::to_string(data.count) + " elements but POSITION has " +
                 std::to_string(n));
    }
    return data;
  };
  // A non-finite UV would make every sample of its texture undefined.
  auto finite_uvs = [&](const char* name) {
    AccessorData data = optional_attribute(name, 2);
    if (!all_finite(data)) {
      ctx.warn(who + " " + name + " has a non-finite value; it is ignored (the set reads as 0, 0)");
      data = AccessorData{};
    }
    return data;
  };
  const AccessorData uvs = finite_uvs("TEXCOORD_0");
  const AccessorData uvs1 = finite_uvs("TEXCOORD_1");
  // COLOR_0 is VEC3 or VEC4 (float or normalized integers, which read_accessor scales).
  AccessorData colors;
  if (const int i = attribute(src, "COLOR_0"); i >= 0) {
    ctx.check_index(i, ctx.model.accessors.size(), "accessor", who + " COLOR_0");
    const auto type = ctx.model.accessors[static_cast<std::size_t>(i)].type;
    colors = optional_attribute("COLOR_0", type == TINYGLTF_TYPE_VEC3 ? 3 : 4);
    if (!all_finite(colors)) {
      ctx.warn(who + " COLOR_0 has a non-finite value; the vertex colours are ignored");
      colors = AccessorData{};
    }
  }
  // TANGENT is only trusted together with NORMAL (the spec requires both).
  AccessorData tangents = normals.count != 0 ? optional_attribute("TANGENT", 4) : AccessorData{};
  for (double v : tangents.values)
    if (!std::isfinite(v)) {
      ctx.warn(who + " TANGENT has a non-finite value; tangents are generated instead");
      tangents = AccessorData{};
      break;
    }

  std::vector<uint32_t> indices;
  if (src.indices >= 0) {
    indices = read_indices(ctx, src.indices, who + " indices");
    for (std::size_t k = 0; k < indices.size(); ++k)
      if (indices[k] >= n)
        ctx.fail(who + " index " + std::to_string(k) + " has value " + std::to_string(indices[k]) +
                 " but the primitive has only " + std::to_string(n) +
                 " vertices: the file is corrupt; re-export it");
  } else {
    if (n > std::numeric_limits<uint32_t>::max()) ctx.fail(who + " has too many vertices");
    indices.resize(n);
    for (std::size_t k = 0; k < n; ++k) indices[k] = static_cast<uint32_t>(k);
  }
  if (indices.size() % 3 != 0) {
    ctx.warn(who + " has " + std::to_string(indices.size()) +
             " indices, not a multiple of 3; the incomplete last triangle was dropped");
    indices.resize(indices.size() - indices.size() % 3);
  }
  const std::size_t zero_area = drop_zero_area_triangles(positions, indices);
  if (indices.empty()) {
    ctx.warn(who + " has no triangles" +
             (zero_area ? " (only " + std::to_string(zero_area) + " zero-area ones)" : std::string()) +
             ", so it was skipped");
    return -1;
  }

  auto vertex_at = [&](std::size_t i) {
    Vertex v;
    v.position = vec3_at(positions, i);
    if (normals.count != 0) v.normal = vec3_at(normals, i);
    if (uvs.count != 0)
      v.uv = {static_cast<float>(uvs.values[2 * i]), static_cast<float>(uvs.values[2 * i + 1])};
    if (uvs1.count != 0)
      v.uv1 = {static_cast<float>(uvs1.values[2 * i]), static_cast<float>(uvs1.values[2 * i + 1])};
    if (colors.count != 0) {
      const std::size_t c = static_cast<std::size_t>(colors.components);
      v.color = {static_cast<float>(colors.values[c * i]), static_cast<float>(colors.values[c * i + 1]),
                 static_cast<float>(colors.values[c * i + 2]), c == 4 ? static_cast<float>(colors.values[c * i + 3]) : 1.0f};
    }
    if (tangents.count != 0)
      v.tangent = {static_cast<float>(tangents.values[4 * i]), static_cast<float>(tangents.values[4 * i + 1]),
                   static_cast<float>(tangents.values[4 * i + 2]),
                   tangents.values[4 * i + 3] < 0.0 ? -1.0f : 1.0f};
    return v;
  };

  // Vertices of this primitive, and its indices relative to them.
  std::vector<Vertex> vertices;
  std::vector<uint32_t> local;
  if (normals.count != 0) {
    vertices.reserve(n);
    for (std::size_t i = 0; i < n; ++i) vertices.push_back(vertex_at(i));
    local = std::move(indices);
  } else {
    // The spec asks for flat normals when NORMAL is missing, which needs one
    // vertex per triangle corner.
    vertices.reserve(indices.size());
    local.reserve(indices.size());
    for (std::size_t t = 0; t < indices.size(); t += 3) {
      Vertex corner[3] = {vertex_at(indices[t]), vertex_at(indices[t + 1]), vertex_at(indices[t + 2])};
      const glm::vec3 nrm = face_normal(corner[0].position, corner[1].position, corner[2].position);
      for (Vertex& v : corner) {
        v.normal = nrm;
        local.push_back(static_cast<uint32_t>(vertices.size()));
        vertices.push_back(v);
      }
    }
  }

  if (tangents.count == 0) {
    // The normal map's UV set drives the tangent frame (glTF spec 3.7.2.1).
    const bool known = material < out.materials.size();
    const uint32_t set = known ? out.materials[material].normal_texture.texcoord : 0;
    generate_tangents(vertices, local, set == 1 && uvs1.count != 0 ? 1 : 0);
  } else {
    orthonormalize_tangents(vertices);
  }

  // vertex_offset is an int32 and first_index a uint32 in vkCmdDrawIndexed.
  constexpr std::size_t k_max_vertices = static_cast<std::size_t>(std::numeric_limits<int32_t>::max());
  constexpr std::size_t k_max_indices = std::numeric_limits<uint32_t>::max();
  if (out.vertices.size() + vertices.size() > k_max_vertices ||
      out.indices.size() + local.size() > k_max_indices)
    ctx.fail(who + " pushes the scene past 2^31 vertices or 2^32 indices; split the scene");

  Primitive prim;
  prim.first_index = static_cast<uint32_t>(out.indices.size());
  prim.index_count = static_cast<uint32_t>(local.size());
  prim.vertex_offset = static_cast<int32_t>(out.vertices.size());
  prim.vertex_count = static_cast<uint32_t>(vertices.size());
  prim.material = material;
  for (const Vertex& v : vertices) prim.bounds.extend(v.position);

  out.vertices.insert(out.vertices.end(), vertices.begin(), vertices.end());
  out.indices.insert(out.indices.end(), local.begin(), local.end());
  out.primitives.push_back(prim);
  return static_cast<int64_t>(out.primitives.size() - 1);
}

}  // namespace

void convert_meshes(const Context& ctx, uint32_t default_material, bool& needs_default_material,
                    Scene& out) {
  needs_default_material = false;
  const auto& m = ctx.model;
  out.meshes.reserve(m.meshes.size());
  for (std::size_t mi = 0; mi < m.meshes.size(); ++mi) {
    const auto& src = m.meshes[mi];
    Mesh mesh;
    mesh.name = src.name.empty() ? "mesh " + std::to_string(mi) : src.name;
    for (std::size_t pi = 0; pi < src.primitives.size(); ++pi) {
      const auto& p = src.primitives[pi];
      const std::string who = "mesh '" + mesh.name + "' primitive " + std::to_string(pi);
      uint32_t material = default_material;
      if (p.material >= 0) {
        ctx.check_index(p.material, m.materials.size(), "material", who);
        material = static_cast<uint32_t>(p.material);
      }
      const int64_t index = convert_primitive(ctx, p, material, who, out);
      if (index < 0) continue;
      if (p.material < 0) needs_default_material = true;
      mesh.primitives.push_back(static_cast<uint32_t>(index));
    }
    out.meshes.push_back(std::move(mesh));
  }
}

}  // namespace skyglass::scene::gltf
