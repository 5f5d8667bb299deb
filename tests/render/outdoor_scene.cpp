#include "outdoor_scene.hpp"

namespace skyglass::test {
namespace {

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

}  // namespace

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
