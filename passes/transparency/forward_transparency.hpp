#pragma once
// Forward transparency, the baseline: BLEND draws sorted back to front by the
// distance from the camera to the centre of each draw's world bounds (ties by
// draw index, so the order is stable), each blended "over" the lit opaque image
// as it is drawn. Exact only where draws do not overlap in depth: intersecting
// or nested objects show the per-object sorting errors this mode exists to show.
#include "passes/transparency/transparent_geometry.hpp"

namespace skyglass::passes {

/// Draw indices back to front by the documented key (exposed for tests).
std::vector<uint32_t> back_to_front_order(const DrawList& draws, const glm::vec3& camera_position);

class ForwardTransparency final : public TransparencyNode {
 public:
  explicit ForwardTransparency(core::Context& ctx);
  rg::ImageHandle add(rg::RenderGraph& graph, const TransparencyInputs& in) override;

 private:
  TransparentGeometry geometry_;
};

}  // namespace skyglass::passes
