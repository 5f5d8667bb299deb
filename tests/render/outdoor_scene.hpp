#pragma once
// Synthetic outdoor geometry for the atmospheric lighting tests: a ground quad
// at y = 0 and upright walls facing the camera at chosen distances, built
// directly as a scene::Scene (no file), so each test knows exactly what it sees.
#include "engine/scene/scene.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace skyglass::test {

struct Wall {
  float distance_m;   ///< along -Z from the origin
  float half_width_m;
  float height_m;
  glm::vec3 base_color;
};

/// Ground of `ground_half_size_m` (0 = none) plus walls; the camera is expected near
/// the origin looking down -Z.
scene::Scene outdoor_scene(float ground_half_size_m, const std::vector<Wall>& walls);

}  // namespace skyglass::test
