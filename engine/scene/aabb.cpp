#include "engine/scene/aabb.hpp"

namespace skyglass::scene {

void Aabb::extend(glm::vec3 p) {
  min = glm::min(min, p);
  max = glm::max(max, p);
}

void Aabb::extend(const Aabb& other) {
  if (other.empty()) return;
  extend(other.min);
  extend(other.max);
}

bool Aabb::empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }

glm::vec3 Aabb::center() const { return empty() ? glm::vec3(0.0f) : (min + max) * 0.5f; }

glm::vec3 Aabb::extent() const { return empty() ? glm::vec3(0.0f) : max - min; }

float Aabb::radius() const { return glm::length(extent()) * 0.5f; }

Aabb Aabb::transformed(const glm::mat4& m) const {
  Aabb out;
  if (empty()) return out;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner{(i & 1) ? max.x : min.x, (i & 2) ? max.y : min.y,
                           (i & 4) ? max.z : min.z};
    out.extend(glm::vec3(m * glm::vec4(corner, 1.0f)));
  }
  return out;
}

}  // namespace skyglass::scene
