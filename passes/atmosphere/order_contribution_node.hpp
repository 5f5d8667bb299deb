#pragma once
// Order-contribution node (adaptive orders): after order k's multiple-scattering
// node, measures the largest relative contribution of that order over all texels
// of the scattering table (shaders/atmosphere/atmosphere_order_contribution.comp)
// into an imported host-readable buffer. Two passes: the table's per-channel
// maximum (the floor of the relative error), then the ratio. Side effects: they
// run whenever they are declared, which is only in adaptive precompute frames.
#include "engine/core/pipeline.hpp"
#include "passes/atmosphere/atmosphere_node.hpp"

namespace skyglass::passes::atmosphere {

class OrderContributionNode {
 public:
  /// The result buffer: 8 uints; [0..2] table maximum per channel, [3..5] the
  /// relative contribution per channel (float bits). Zero it before the frame.
  static constexpr VkDeviceSize k_result_bytes = 8 * sizeof(uint32_t);

  explicit OrderContributionNode(core::Context& ctx);
  void add(rg::RenderGraph& graph, const NodeInputs& in, uint32_t order, rg::ImageHandle delta,
           rg::ImageHandle scattering, rg::BufferHandle result) const;

  /// The relative contribution (largest over the three channels) from the buffer's bytes.
  static double contribution(const void* result_bytes);

 private:
  core::PipelineLayout layout_;
  core::Pipeline pipeline_;
};

}  // namespace skyglass::passes::atmosphere
