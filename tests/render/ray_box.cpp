#include "ray_box.hpp"

#include <algorithm>
#include <cmath>

namespace skyglass::test {

std::optional<BoxHit> intersect_box(glm::vec3 origin, glm::vec3 direction, const scene::Aabb& box) {
  float t_near = -INFINITY, t_far = INFINITY;
  int axis = -1;
  float sign = 0.0f;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(direction[a]) < 1e-12f) {
      if (origin[a] < box.min[a] || origin[a] > box.max[a]) return std::nullopt;
      continue;
    }
    float t0 = (box.min[a] - origin[a]) / direction[a];
    float t1 = (box.max[a] - origin[a]) / direction[a];
    float entering_sign = -1.0f;  // entering through the min face
    if (t0 > t1) {
      std::swap(t0, t1);
      entering_sign = 1.0f;
    }
    if (t0 > t_near) {
      t_near = t0;
      axis = a;
      sign = entering_sign;
    }
    t_far = std::min(t_far, t1);
  }
  if (axis < 0 || t_near > t_far || t_near <= 0.0f) return std::nullopt;
  glm::vec3 n(0.0f);
  n[axis] = sign;
  return BoxHit{t_near, n};
}

glm::vec3 pixel_ray(const glm::mat4& inverse_view_projection, glm::vec3 camera, uint32_t x, uint32_t y, uint32_t width,
                    uint32_t height) {
  const glm::vec2 ndc((float(x) + 0.5f) / float(width) * 2.0f - 1.0f, (float(y) + 0.5f) / float(height) * 2.0f - 1.0f);
  const glm::vec4 far_point = inverse_view_projection * glm::vec4(ndc, 0.5f, 1.0f);
  return glm::normalize(glm::vec3(far_point) / far_point.w - camera);
}

}  // namespace skyglass::test
