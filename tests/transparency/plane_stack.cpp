#include "plane_stack.hpp"

#include <algorithm>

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

}  // namespace skyglass::test
