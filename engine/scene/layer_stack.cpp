#include "engine/scene/layer_stack.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace skyglass::scene {
namespace {
constexpr float k_yfov = 1.0471976f;  // 60 degrees
}

Scene layer_stack(const std::vector<Layer>& layers, const std::vector<uint32_t>& draw_order, bool lit) {
  Scene s;
  s.source = "layer stack";
  for (const Layer& l : layers) {
    Material m;
    m.name = "layer";
    m.base_color_factor = glm::vec4(l.color, l.alpha);
    m.alpha_mode = AlphaMode::Blend;
    m.unlit = !lit;
    m.metallic_factor = 0.0f;
    m.roughness_factor = 0.5f;
    m.double_sided = true;
    s.materials.push_back(m);
  }
  for (const uint32_t i : draw_order) {
    // Wide enough to cover the view at any aspect up to 4:1.
    const float z = -float(layers[i].distance_m);
    const float h = float(layers[i].distance_m) * std::tan(k_yfov / 2.0f) * 5.0f;
    const std::array<glm::vec3, 4> corners{glm::vec3(-h, -h, z), glm::vec3(h, -h, z), glm::vec3(h, h, z),
                                           glm::vec3(-h, h, z)};
    Primitive p;
    p.first_index = static_cast<uint32_t>(s.indices.size());
    p.index_count = 6;
    p.vertex_offset = static_cast<int32_t>(s.vertices.size());
    p.vertex_count = 4;
    p.material = i;
    for (const glm::vec3& c : corners) {
      Vertex v;
      v.position = c;
      v.normal = glm::vec3(0, 0, 1);
      s.vertices.push_back(v);
      p.bounds.extend(c);
    }
    for (uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) s.indices.push_back(k);
    Draw d;
    d.primitive = static_cast<uint32_t>(s.primitives.size());
    s.primitives.push_back(p);
    s.draws.push_back(d);
    s.bounds.extend(p.bounds);
  }
  return s;
}

ViewSetup layer_stack_view(uint32_t width, uint32_t height) {
  Camera cam;
  cam.yfov = k_yfov;
  cam.znear = 0.05f;
  cam.zfar = 0.0f;
  return camera_view(cam, float(width) / float(height));
}

std::vector<Layer> test_layers(uint32_t n, float alpha) {
  const std::array<glm::vec3, 7> palette{glm::vec3(1, 0, 0), glm::vec3(0, 1, 0),   glm::vec3(0, 0, 1),
                                         glm::vec3(1e4f, 0, 0), glm::vec3(0, 50, 1e4f), glm::vec3(1e3f),
                                         glm::vec3(0.2f, 0.7f, 0.05f)};
  std::vector<Layer> layers;
  for (uint32_t i = 0; i < n; ++i) layers.push_back({1.0 + 0.37 * i, palette[i % palette.size()], alpha});
  return layers;
}

}  // namespace skyglass::scene
