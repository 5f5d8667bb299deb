// Axis-aligned bounding boxes: per-primitive bounds in object space, scene
// bounds in world space. Used to frame cameras and to fit depth ranges.
#pragma once

#include <glm/glm.hpp>

#include <limits>

namespace skyglass::scene {

/// An axis-aligned box. A default-constructed box is empty (min = +inf,
/// max = -inf), so extending it with the first point yields that point.
struct Aabb {
  glm::vec3 min{std::numeric_limits<float>::infinity()};
  glm::vec3 max{-std::numeric_limits<float>::infinity()};

  void extend(glm::vec3 p);
  void extend(const Aabb& other);
  /// True until at least one point was added.
  bool empty() const;
  /// Midpoint; (0,0,0) for an empty box.
  glm::vec3 center() const;
  /// The full size, max - min (not the half size); (0,0,0) for an empty box.
  glm::vec3 extent() const;
  /// Radius of the sphere around center() that holds the box: length(extent()) / 2.
  float radius() const;
  /// The box around all eight corners after transforming them by m (points,
  /// w = 1). Empty stays empty.
  Aabb transformed(const glm::mat4& m) const;
};

}  // namespace skyglass::scene
