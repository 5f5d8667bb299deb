#include "outdoor_scene.hpp"

#include <utility>

namespace skyglass::test {

void add_quad(scene::Scene& s, const glm::vec3 corners[4], glm::vec3 normal, uint32_t material) {
  scene::Primitive p;
  p.first_index = static_cast<uint32_t>(s.indices.size());
  p.index_count = 6;
  p.vertex_offset = static_cast<int32_t>(s.vertices.size());
  p.vertex_count = 4;
  p.material = material;
  for (int i = 0; i < 4; ++i) {
    scene::Vertex v;
    v.position = corners[i];
    v.normal = normal;
    v.uv = glm::vec2(i == 1 || i == 2 ? 1.0f : 0.0f, i >= 2 ? 1.0f : 0.0f);
    s.vertices.push_back(v);
    p.bounds.extend(corners[i]);
  }
  for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) s.indices.push_back(i);  // counter-clockwise seen from `normal`
  scene::Draw d;
  d.primitive = static_cast<uint32_t>(s.primitives.size());
  s.primitives.push_back(p);
  s.draws.push_back(d);
  s.bounds.extend(p.bounds);
}

namespace {

// The top face (y = hi.y, facing +Y) as four quads around a square hole.
void add_roof_with_hole(scene::Scene& s, glm::vec3 lo, glm::vec3 hi, float hole, uint32_t material) {
  const glm::vec2 c(0.5f * (lo.x + hi.x), 0.5f * (lo.z + hi.z));
  const float xs[4] = {lo.x, c.x - hole, c.x + hole, hi.x}, zs[4] = {lo.z, c.y - hole, c.y + hole, hi.z};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      if (i == 1 && k == 1) continue;  // the hole
      const glm::vec3 q[4] = {{xs[i], hi.y, zs[k + 1]}, {xs[i + 1], hi.y, zs[k + 1]}, {xs[i + 1], hi.y, zs[k]},
                              {xs[i], hi.y, zs[k]}};
      add_quad(s, q, glm::vec3(0, 1, 0), material);
    }
}

}  // namespace

void add_closed_box(scene::Scene& s, glm::vec3 lo, glm::vec3 hi, glm::vec3 base_color, float roof_hole_half_m) {
  scene::Material m;
  m.name = "box";
  m.base_color_factor = glm::vec4(base_color, 1.0f);
  m.metallic_factor = 0.0f;
  m.roughness_factor = 1.0f;
  m.double_sided = true;  // seen from inside and outside
  s.materials.push_back(m);
  const uint32_t material = static_cast<uint32_t>(s.materials.size() - 1);
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      glm::vec3 c[4];
      for (int i = 0; i < 4; ++i) {
        c[i][axis] = side ? hi[axis] : lo[axis];
        c[i][u] = (i == 1 || i == 2) ? hi[u] : lo[u];
        c[i][v] = i >= 2 ? hi[v] : lo[v];
      }
      glm::vec3 normal(0.0f);
      normal[axis] = side ? 1.0f : -1.0f;
      if (axis == 1 && side && roof_hole_half_m > 0.0f) {
        add_roof_with_hole(s, lo, hi, roof_hole_half_m, material);
        continue;
      }
      if (!side) std::swap(c[1], c[3]);  // keep the winding counter-clockwise seen from `normal`
      add_quad(s, c, normal, material);
    }
}

scene::Scene outdoor_scene(float ground_half_size_m, const std::vector<Wall>& walls) {
  scene::Scene s;
  s.source = "synthetic outdoor scene";
  scene::Material ground;
  ground.name = "ground";
  ground.base_color_factor = glm::vec4(0.2f, 0.2f, 0.2f, 1.0f);
  ground.metallic_factor = 0.0f;
  ground.roughness_factor = 1.0f;
  s.materials.push_back(ground);
  if (ground_half_size_m > 0.0f) {
    const float h = ground_half_size_m;
    const glm::vec3 c[4] = {{-h, 0, h}, {h, 0, h}, {h, 0, -h}, {-h, 0, -h}};
    add_quad(s, c, glm::vec3(0, 1, 0), 0);
  }
  for (const Wall& w : walls) {
    scene::Material m = ground;
    m.name = "wall";
    m.base_color_factor = glm::vec4(w.base_color, 1.0f);
    s.materials.push_back(m);
    const float z = -w.distance_m, x = w.half_width_m;
    const glm::vec3 c[4] = {{-x, 0, z}, {x, 0, z}, {x, w.height_m, z}, {-x, w.height_m, z}};
    add_quad(s, c, glm::vec3(0, 0, 1), static_cast<uint32_t>(s.materials.size() - 1));
  }
  return s;
}

}  // namespace skyglass::test
