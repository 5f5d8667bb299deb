#include "plane_stack.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace skyglass::test {
namespace {
constexpr float k_yfov = 1.0471976f;  // 60 degrees
}

scene::Scene plane_stack(const std::vector<Layer>& layers, const std::vector<uint32_t>& draw_order) {
  scene::Scene s;
  s.source = "plane stack";
  for (const Layer& l : layers) {
    scene::Material m;
    m.name = "layer";
    m.base_color_factor = glm::vec4(l.color, l.alpha);
    m.alpha_mode = scene::AlphaMode::Blend;
    m.unlit = true;
    m.double_sided = true;
    s.materials.push_back(m);
  }
  for (const uint32_t i : draw_order) {
    // Wide enough to cover the view at any aspect up to 4:1.
    const float z = -float(layers[i].distance_m);
    const float h = float(layers[i].distance_m) * std::tan(k_yfov / 2.0f) * 5.0f;
    const std::array<glm::vec3, 4> corners{glm::vec3(-h, -h, z), glm::vec3(h, -h, z), glm::vec3(h, h, z),
                                           glm::vec3(-h, h, z)};
    scene::Primitive p;
    p.first_index = static_cast<uint32_t>(s.indices.size());
    p.index_count = 6;
    p.vertex_offset = static_cast<int32_t>(s.vertices.size());
    p.vertex_count = 4;
    p.material = i;
    for (const glm::vec3& c : corners) {
      scene::Vertex v;
      v.position = c;
      v.normal = glm::vec3(0, 0, 1);
      s.vertices.push_back(v);
      p.bounds.extend(c);
    }
    for (uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) s.indices.push_back(k);
    scene::Draw d;
    d.primitive = static_cast<uint32_t>(s.primitives.size());
    s.primitives.push_back(p);
    s.draws.push_back(d);
    s.bounds.extend(p.bounds);
  }
  return s;
}

scene::ViewSetup stack_view(uint32_t width, uint32_t height) {
  scene::Camera cam;
  cam.yfov = k_yfov;
  cam.znear = 0.05f;
  cam.zfar = 0.0f;
  return scene::camera_view(cam, float(width) / float(height));
}

glm::dvec3 composite_over_black(std::vector<Layer> layers) {
  std::stable_sort(layers.begin(), layers.end(),
                   [](const Layer& a, const Layer& b) { return a.distance_m < b.distance_m; });
  glm::dvec3 color(0.0);
  double transmittance = 1.0;
  for (const Layer& l : layers) {
    color += transmittance * double(l.alpha) * glm::dvec3(l.color);
    transmittance *= 1.0 - double(l.alpha);
  }
  return color;
}

glm::dvec3 composite_with_tail(std::vector<Layer> layers, size_t kept) {
  std::stable_sort(layers.begin(), layers.end(),
                   [](const Layer& a, const Layer& b) { return a.distance_m < b.distance_m; });
  glm::dvec3 color(0.0);
  double transmittance = 1.0;
  glm::dvec3 tail_color(0.0);
  double tail_alpha = 0.0, tail_transmittance = 1.0;
  for (size_t i = 0; i < layers.size(); ++i) {
    const double a = layers[i].alpha;
    if (i < kept) {
      color += transmittance * a * glm::dvec3(layers[i].color);
      transmittance *= 1.0 - a;
    } else {
      tail_color += a * glm::dvec3(layers[i].color);
      tail_alpha += a;
      tail_transmittance *= 1.0 - a;
    }
  }
  if (tail_alpha > 0.0) color += transmittance * (tail_color / tail_alpha) * (1.0 - tail_transmittance);
  return color;
}

std::vector<Layer> test_layers(uint32_t n, float alpha) {
  const std::array<glm::vec3, 7> palette{glm::vec3(1, 0, 0), glm::vec3(0, 1, 0),   glm::vec3(0, 0, 1),
                                         glm::vec3(1e4f, 0, 0), glm::vec3(0, 50, 1e4f), glm::vec3(1e3f),
                                         glm::vec3(0.2f, 0.7f, 0.05f)};
  std::vector<Layer> layers;
  for (uint32_t i = 0; i < n; ++i) layers.push_back({1.0 + 0.37 * i, palette[i % palette.size()], alpha});
  return layers;
}

}  // namespace skyglass::test
