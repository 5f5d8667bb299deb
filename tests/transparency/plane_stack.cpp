#include "plane_stack.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace skyglass::test {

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

std::vector<Layer> nearest_layers(std::vector<Layer> layers, size_t kept) {
  std::stable_sort(layers.begin(), layers.end(),
                   [](const Layer& a, const Layer& b) { return a.distance_m < b.distance_m; });
  if (layers.size() > kept) layers.resize(kept);
  return layers;
}

renderer::FrameSettings plain_settings(skyglass::Transparency t) {
  renderer::FrameSettings s;
  s.width = k_width;
  s.height = k_height;
  s.lighting = renderer::LightingMode::Plain;
  s.transparency.technique = t;
  return s;
}

std::vector<uint32_t> shuffled(uint32_t n, uint32_t seed) {
  std::vector<uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::mt19937 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  return order;
}

double max_relative_error(const renderer::Frame& f, const glm::dvec3& expected) {
  const double scale = std::max({expected.r, expected.g, expected.b, 1e-6});
  double worst = 0.0;
  for (size_t p = 0; p < size_t(f.width) * f.height; ++p)
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(double(f.radiance[4 * p + c]) - expected[c]) / scale);
  return worst;
}

StackResult render_stack(renderer::Renderer& r, const std::vector<Layer>& layers, const std::vector<uint32_t>& order,
                         const renderer::FrameSettings& s) {
  r.load_scene(plane_stack(layers, order));
  StackResult out;
  out.frame = r.render(stack_view(s.width, s.height), s);
  out.error = max_relative_error(out.frame, composite_over_black(layers));
  return out;
}

}  // namespace skyglass::test
