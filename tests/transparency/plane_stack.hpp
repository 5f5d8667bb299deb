// CPU references for the transparency tests: the exact composite of a layer
// stack (engine/scene/layer_stack.hpp) in double precision, sorted "over" a black
// background, and the linked list's documented tail merge; and the helpers that
// render a stack and measure it against them.
#pragma once

#include "engine/renderer/renderer.hpp"
#include "engine/scene/layer_stack.hpp"

#include <glm/glm.hpp>

#include <cstddef>
#include <vector>

namespace skyglass::test {

using scene::Layer;
using scene::test_layers;
inline scene::Scene plane_stack(const std::vector<Layer>& layers, const std::vector<uint32_t>& order) {
  return scene::layer_stack(layers, order);
}
inline scene::ViewSetup stack_view(uint32_t width, uint32_t height) { return scene::layer_stack_view(width, height); }

/// Exact composite over black: layers sorted near to far (stable for equal distances).
glm::dvec3 composite_over_black(std::vector<Layer> layers);

/// The linked list's documented result past its sort limit: the `kept` nearest
/// layers composited exactly, the rest as one layer of coverage 1 - prod(1 - alpha)
/// and colour sum(alpha c) / sum(alpha) behind them.
glm::dvec3 composite_with_tail(std::vector<Layer> layers, size_t kept);

/// The `kept` nearest layers of a stack.
std::vector<Layer> nearest_layers(std::vector<Layer> layers, size_t kept);

constexpr uint32_t k_width = 48, k_height = 32;

/// k_width x k_height, plain lighting (radiance = composite, no exposure), technique `t`.
renderer::FrameSettings plain_settings(skyglass::Transparency t);

/// 0..n-1 shuffled by `seed`.
std::vector<uint32_t> shuffled(uint32_t n, uint32_t seed);

/// Largest error over all pixels relative to the expected pixel's largest channel.
double max_relative_error(const renderer::Frame& f, const glm::dvec3& expected);

struct StackResult {
  double error = 0.0;  ///< max_relative_error against composite_over_black(layers)
  renderer::Frame frame;
};

StackResult render_stack(renderer::Renderer& r, const std::vector<Layer>& layers, const std::vector<uint32_t>& order,
                         const renderer::FrameSettings& s);

}  // namespace skyglass::test
