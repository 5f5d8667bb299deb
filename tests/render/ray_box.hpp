#pragma once
// Analytic ray / axis-aligned box intersection: the ground truth the box
// rendering tests compare the rasterized image against.
#include "engine/scene/aabb.hpp"

#include <glm/glm.hpp>

#include <optional>

namespace skyglass::test {

struct BoxHit {
  float distance;   ///< along the unit ray direction
  glm::vec3 normal; ///< outward face normal (axis-aligned)
};

std::optional<BoxHit> intersect_box(glm::vec3 origin, glm::vec3 direction, const scene::Aabb& box);

/// World-space unit ray through the centre of pixel (x, y) of a view.
glm::vec3 pixel_ray(const glm::mat4& inverse_view_projection, glm::vec3 camera, uint32_t x, uint32_t y, uint32_t width,
                    uint32_t height);

}  // namespace skyglass::test
