#include "engine/scene/large_triangles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace skyglass::scene {
namespace {

/// The largest factor by which any draw of each primitive stretches a length.
std::vector<float> primitive_scales(const Scene& s) {
  std::vector<float> scale(s.primitives.size(), 0.0f);
  for (const Draw& d : s.draws) {
    if (d.primitive >= scale.size()) continue;
    const glm::mat3 m(d.world);
    const float k = std::max({glm::length(m[0]), glm::length(m[1]), glm::length(m[2])});
    if (std::isfinite(k)) scale[d.primitive] = std::max(scale[d.primitive], k);
  }
  return scale;
}

float longest_edge(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  return std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
}

/// Grid divisions for a triangle whose longest edge is `world_edge`: the
/// smallest power of two that brings it to `max_edge` or below.
uint32_t divisions(float world_edge, float max_edge) {
  uint32_t n = 1;
  while (world_edge / float(n) > max_edge && n < 4096) n *= 2;
  return n;
}

Vertex blend(const Vertex& a, const Vertex& b, const Vertex& c, float u, float v) {
  const float w = 1.0f - u - v;
  Vertex r;
  r.position = w * a.position + u * b.position + v * c.position;
  r.normal = w * a.normal + u * b.normal + v * c.normal;
  if (glm::dot(r.normal, r.normal) > 0.0f) r.normal = glm::normalize(r.normal);
  r.uv = w * a.uv + u * b.uv + v * c.uv;
  r.uv1 = w * a.uv1 + u * b.uv1 + v * c.uv1;
  glm::vec3 t = w * glm::vec3(a.tangent) + u * glm::vec3(b.tangent) + v * glm::vec3(c.tangent);
  if (glm::dot(t, t) > 0.0f) t = glm::normalize(t);
  r.tangent = glm::vec4(t, a.tangent.w);
  r.color = w * a.color + u * b.color + v * c.color;
  return r;
}

template <typename F>
void for_each_triangle(const Scene& s, const Primitive& p, F&& f) {
  for (uint32_t t = 0; t + 2 < p.index_count; t += 3) {
    const uint32_t* i = &s.indices[p.first_index + t];
    f(i[0], i[1], i[2]);
  }
}

bool in_range(const Scene& s, const Primitive& p, uint32_t i) {
  return i < p.vertex_count && size_t(p.vertex_offset) + i < s.vertices.size();
}

}  // namespace

namespace {

// has_large_triangles() with the primitives' scales already known.
bool any_large(const Scene& s, const std::vector<float>& scale, float max_edge_m) {
  for (size_t pi = 0; pi < s.primitives.size(); ++pi) {
    const Primitive& p = s.primitives[pi];
    if (scale[pi] <= 0.0f || p.bounds.empty()) continue;
    // Cheap rejection: no edge is longer than the bounds' diagonal.
    if (glm::length(p.bounds.max - p.bounds.min) * scale[pi] <= max_edge_m) continue;
    bool large = false;
    for_each_triangle(s, p, [&](uint32_t a, uint32_t b, uint32_t c) {
      if (large || !in_range(s, p, a) || !in_range(s, p, b) || !in_range(s, p, c)) return;
      const Vertex* v = &s.vertices[size_t(p.vertex_offset)];
      large = longest_edge(v[a].position, v[b].position, v[c].position) * scale[pi] > max_edge_m;
    });
    if (large) return true;
  }
  return false;
}

}  // namespace

bool has_large_triangles(const Scene& s, float max_edge_m) {
  return any_large(s, primitive_scales(s), max_edge_m);
}

std::optional<SplitGeometry> split_large_triangles(const Scene& s, float max_edge_m) {
  if (!(max_edge_m > 0.0f)) throw std::invalid_argument("split_large_triangles: the edge bound must be positive");
  const std::vector<float> scale = primitive_scales(s);
  if (!any_large(s, scale, max_edge_m)) return std::nullopt;
  SplitGeometry g;
  std::vector<Vertex>& vertices = g.vertices;
  std::vector<uint32_t>& indices = g.indices;
  vertices.reserve(s.vertices.size());
  indices.reserve(s.indices.size());
  g.primitives = s.primitives;
  for (size_t pi = 0; pi < s.primitives.size(); ++pi) {
    const Primitive& in = s.primitives[pi];
    Primitive& p = g.primitives[pi];
    const size_t base = vertices.size();
    const Vertex* src = in.vertex_count ? &s.vertices[size_t(in.vertex_offset)] : nullptr;
    vertices.insert(vertices.end(), src, src + in.vertex_count);
    const uint32_t first_index = static_cast<uint32_t>(indices.size());
    for_each_triangle(s, in, [&](uint32_t a, uint32_t b, uint32_t c) {
      const bool valid = in_range(s, in, a) && in_range(s, in, b) && in_range(s, in, c);
      const uint32_t n =
          valid && scale[pi] > 0.0f
              ? divisions(longest_edge(src[a].position, src[b].position, src[c].position) * scale[pi], max_edge_m)
              : 1u;
      if (n == 1) {
        indices.insert(indices.end(), {a, b, c});
        return;
      }
      ++g.triangles_split;
      // Grid point (i, j) = a + i/n (b - a) + j/n (c - a), i + j <= n; row j
      // holds n - j + 1 points. Both triangle kinds keep the winding of (a, b, c).
      std::vector<uint32_t> row_start(n + 1);
      for (uint32_t j = 0, k = static_cast<uint32_t>(vertices.size() - base); j <= n; ++j) {
        row_start[j] = k;
        for (uint32_t i = 0; i + j <= n; ++i, ++k)
          vertices.push_back(blend(src[a], src[b], src[c], float(i) / float(n), float(j) / float(n)));
      }
      const auto at = [&](uint32_t i, uint32_t j) { return row_start[j] + i; };
      for (uint32_t j = 0; j < n; ++j)
        for (uint32_t i = 0; i + j < n; ++i) {
          indices.insert(indices.end(), {at(i, j), at(i + 1, j), at(i, j + 1)});
          if (i + j + 1 < n) indices.insert(indices.end(), {at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    });
    if (vertices.size() - base > std::numeric_limits<uint32_t>::max())
      throw std::runtime_error("splitting the large triangles of '" + s.source + "' needs more than 2^32 vertices");
    p.vertex_offset = static_cast<int32_t>(base);
    p.vertex_count = static_cast<uint32_t>(vertices.size() - base);
    p.first_index = first_index;
    p.index_count = static_cast<uint32_t>(indices.size()) - first_index;
  }
  return g;
}

}  // namespace skyglass::scene
