// Layer stacks: N full-screen quads facing a camera at the origin, each its own
// BLEND material, the analytic scene of the transparency measurements (tests,
// skyglass-bench-transparency): every pixel sees the same N layers, so the exact
// composite is known and each technique's error and cost per layer is measurable.
#pragma once

#include "engine/scene/scene.hpp"
#include "engine/scene/view.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace skyglass::scene {

struct Layer {
  double distance_m = 1.0;
  glm::vec3 color{1.0f};  ///< base colour (unlit: the radiance, may be HDR)
  float alpha = 0.5f;
};

/// Quads in `draw_order` (indices into `layers`), each its own double-sided BLEND
/// material, unlit unless `lit` (then metallic 0, roughness 0.5, lit by the frame's sun).
Scene layer_stack(const std::vector<Layer>& layers, const std::vector<uint32_t>& draw_order, bool lit = false);

/// The camera the stacks are built for: at the origin, looking down -Z, 60 degree vertical FOV.
ViewSetup layer_stack_view(uint32_t width, uint32_t height);

/// N layers at distinct distances (1 m + 0.37 m steps) cycling through saturated
/// and HDR colours (up to 1e4), all with `alpha`.
std::vector<Layer> test_layers(uint32_t n, float alpha);

}  // namespace skyglass::scene
