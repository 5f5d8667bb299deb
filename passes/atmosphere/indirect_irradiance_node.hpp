#pragma once
// Indirect irradiance node (one per order k >= 2): sky irradiance on a horizontal
// surface from scattering order k-1. Reads single scattering (k = 2) or the
// previous multiple delta; writes the persistent "atmosphere.delta_irradiance"
// (lights the ground in the next density step) and accumulates the renderer's
// "atmosphere.irradiance" (order 2 starts it). With one order only, add_zero()
// clears the irradiance table instead (single scattering has no sky irradiance).
#include "engine/core/pipeline.hpp"
#include "passes/atmosphere/atmosphere_node.hpp"

namespace skyglass::passes::atmosphere {

struct IndirectIrradiance {
  rg::ImageHandle delta, irradiance;
};

struct IndirectInputs {
  uint32_t order = 2;
  rg::ImageHandle single_rayleigh, single_mie;  ///< read when order == 2
  rg::ImageHandle previous_multiple;            ///< read when order > 2
  rg::ImageHandle irradiance;                   ///< accumulated so far (order > 2)
  rg::ImageHandle previous_delta;               ///< the delta table of the previous order (order > 2)
};

class IndirectIrradianceNode {
 public:
  explicit IndirectIrradianceNode(core::Context& ctx);
  IndirectIrradiance add(rg::RenderGraph& graph, const NodeInputs& in, const IndirectInputs& inputs,
                         uint64_t cache_key) const;
  rg::ImageHandle add_zero(rg::RenderGraph& graph, const NodeInputs& in, uint64_t cache_key) const;

 private:
  core::PipelineLayout layout_;
  core::Pipeline pipeline_;
};

}  // namespace skyglass::passes::atmosphere
