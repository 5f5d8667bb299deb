// Plane stacks for the transparency tests: N full-screen unlit BLEND quads
// facing a camera at the origin, and the exact composite computed on the CPU
// in double precision (sorted "over", black background).
#pragma once

#include "engine/scene/scene.hpp"
#include "engine/scene/view.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace skyglass::test {

struct Layer {
  double distance_m = 1.0;
  glm::vec3 color{1.0f};  ///< unlit radiance (may be HDR)
  float alpha = 0.5f;
};

/// Quads in `draw_order` (indices into `layers`), each its own unlit BLEND material.
scene::Scene plane_stack(const std::vector<Layer>& layers, const std::vector<uint32_t>& draw_order);

/// The camera the stacks are built for: at the origin, looking down -Z, 60 degree vertical FOV.
scene::ViewSetup stack_view(uint32_t width, uint32_t height);

/// Exact composite over black: layers sorted near to far (stable for equal distances).
glm::dvec3 composite_over_black(std::vector<Layer> layers);

/// The linked list's documented result past its sort limit: the `kept` nearest
/// layers composited exactly, the rest as one layer of coverage 1 - prod(1 - alpha)
/// and colour sum(alpha c) / sum(alpha) behind them.
glm::dvec3 composite_with_tail(std::vector<Layer> layers, size_t kept);

/// N layers at distinct distances (1 m + 0.37 m steps) cycling through saturated
/// and HDR colours (up to 1e4), all with `alpha`.
std::vector<Layer> test_layers(uint32_t n, float alpha);

}  // namespace skyglass::test
