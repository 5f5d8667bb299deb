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

/// One quad (corners counter-clockwise seen from `normal`) drawn with `material`.
void add_quad(scene::Scene& s, const glm::vec3 corners[4], glm::vec3 normal, uint32_t material);
/// A closed, double-sided box from `min` to `max` (six faces, one new material):
/// a camera inside sees no background in any direction. `roof_hole_half_m` > 0
/// leaves a square hole of that half size in the middle of the top face.
void add_closed_box(scene::Scene& s, glm::vec3 min, glm::vec3 max, glm::vec3 base_color, float roof_hole_half_m = 0.0f);

}  // namespace skyglass::test
