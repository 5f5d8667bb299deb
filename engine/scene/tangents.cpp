// Tangent generation for primitives that have no TANGENT attribute but may
// be normal mapped (several real assets need it; the validator reports
// MESH_PRIMITIVE_GENERATED_TANGENT_SPACE for them).
//
// Method: per-triangle UV gradients accumulated per vertex (Lengyel 2001),
// then Gram-Schmidt against the vertex normal. This is MikkTSpace-like, not
// MikkTSpace: vertices are not split where the tangent frames of adjacent
// triangles disagree, and triangles are weighted by their area rather than
// by corner angle, so UV seams can show small differences from a MikkTSpace
// baker.
//
// Handedness: as MikkTSpace computes it on the glTF texture coordinates
// themselves (glTF 2.0 spec 3.7.2.1), the bitangent cross(normal, tangent) * w
// points along +dP/dv. The tangents stored in TwoSidedPlane (an exporter's
// MikkTSpace output) agree; a test compares them.
#include "engine/scene/tangents.hpp"

#include <cmath>

namespace skyglass::scene {
namespace {

// Any unit vector perpendicular to n.
glm::vec3 perpendicular(glm::vec3 n) {
  const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(axis, n));
}

glm::vec3 unit_normal(const Vertex& v) {
  const float len = glm::length(v.normal);
  return len > 1e-12f && std::isfinite(len) ? v.normal / len : glm::vec3(0, 0, 1);
}

// Removes the normal component of t; falls back to any perpendicular.
glm::vec3 tangent_against(glm::vec3 n, glm::vec3 t) {
  const glm::vec3 o = t - n * glm::dot(n, t);
  const float len = glm::length(o);
  return len > 1e-12f && std::isfinite(len) ? o / len : perpendicular(n);
}

}  // namespace

void generate_tangents(std::vector<Vertex>& vertices, const std::vector<uint32_t>& indices, uint32_t uv_set) {
  std::vector<glm::vec3> du(vertices.size(), glm::vec3(0.0f));  // sum of dP/du
  std::vector<glm::vec3> dv(vertices.size(), glm::vec3(0.0f));  // sum of dP/dv
  const auto uv_of = [&](const Vertex& v) { return uv_set == 1 ? v.uv1 : v.uv; };
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const uint32_t i0 = indices[t], i1 = indices[t + 1], i2 = indices[t + 2];
    const glm::vec3 e1 = vertices[i1].position - vertices[i0].position;
    const glm::vec3 e2 = vertices[i2].position - vertices[i0].position;
    const glm::vec2 w1 = uv_of(vertices[i1]) - uv_of(vertices[i0]);
    const glm::vec2 w2 = uv_of(vertices[i2]) - uv_of(vertices[i0]);
    const float det = w1.x * w2.y - w2.x * w1.y;
    if (!(std::abs(det) > 1e-20f) || !std::isfinite(det)) continue;  // degenerate UVs
    // Weighting by |det| keeps each triangle's contribution proportional to
    // its area in 3D, whatever its UV size.
    const float sign = det < 0.0f ? -1.0f : 1.0f;
    const glm::vec3 sdir = (e1 * w2.y - e2 * w1.y) * sign;
    const glm::vec3 tdir = (e2 * w1.x - e1 * w2.x) * sign;
    if (!std::isfinite(sdir.x + sdir.y + sdir.z + tdir.x + tdir.y + tdir.z)) continue;
    for (uint32_t i : {i0, i1, i2}) {
      du[i] += sdir;
      dv[i] += tdir;
    }
  }
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const glm::vec3 n = unit_normal(vertices[i]);
    const glm::vec3 t = tangent_against(n, du[i]);
    const float w = glm::dot(glm::cross(n, t), dv[i]) < 0.0f ? -1.0f : 1.0f;
    vertices[i].tangent = glm::vec4(t, w);
  }
}

void orthonormalize_tangents(std::vector<Vertex>& vertices) {
  for (Vertex& v : vertices) {
    const glm::vec3 n = unit_normal(v);
    v.tangent = glm::vec4(tangent_against(n, glm::vec3(v.tangent)), v.tangent.w < 0.0f ? -1.0f : 1.0f);
  }
}

}  // namespace skyglass::scene
