// CPU references for the transparency tests: the exact composite of a layer
// stack (engine/scene/layer_stack.hpp) in double precision, sorted "over" a black
// background, and the linked list's documented tail merge.
#pragma once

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

}  // namespace skyglass::test
