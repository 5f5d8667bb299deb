#pragma once
// Sky-visibility node: proves on the GPU, from this frame's depth, whether any
// pixel shows the background (sky, or the planet's ground beyond the scene).
// Reads every texel of the G-buffer depth (compute, shaders/atmosphere/
// atmosphere_sky_visibility.comp); writes the 32-bit predicate it owns, a
// host-visible buffer that drives VK_EXT_conditional_rendering around the
// sky-only work (the fast sky path's sky-view table) and that the host reads
// back after the frame. Why: omitting sky work is safe only with proof, and the
// proof must come from the frame being drawn (docs/sky-skipping.md).
#include "engine/core/buffer.hpp"
#include "engine/core/pipeline.hpp"
#include "engine/core/sampler.hpp"
#include "rendergraph/executor/resource_pool.hpp"
#include "rendergraph/graph.hpp"

namespace skyglass::passes::atmosphere {

class SkyVisibilityNode {
 public:
  static constexpr const char* k_pass_name = "sky_visibility";
  static constexpr const char* k_predicate_name = "sky_visibility.predicate";

  explicit SkyVisibilityNode(core::Context& ctx);

  /// Clears the predicate (host write); call before each execution of a graph that holds the node.
  void begin_frame();
  /// Declares the classification of `depth` (the G-buffer's, `width` x `height`);
  /// returns the predicate for PassBuilder::conditional_on(): 1 when a texel is at
  /// the far plane (depth >= 1, the lighting pass's background test), else 0.
  rg::BufferHandle add(rg::RenderGraph& graph, rg::ImageHandle depth, uint32_t width, uint32_t height) const;
  /// The predicate after the frame: whether this frame showed the background.
  bool sky_visible() const;

 private:
  core::PipelineLayout layout_;
  core::Pipeline pipeline_;
  core::Sampler nearest_;
  core::Buffer predicate_;
};

}  // namespace skyglass::passes::atmosphere
