#pragma once
// Multiple scattering node (one per order k >= 2): the density J_k integrated
// along every table ray. Reads transmittance and the density; writes the
// persistent "atmosphere.delta_multiple" (input of order k+1) and accumulates the
// renderer's "atmosphere.scattering" (order 2 starts it from single Rayleigh).
#include "engine/core/pipeline.hpp"
#include "passes/atmosphere/atmosphere_node.hpp"

namespace skyglass::passes::atmosphere {

struct MultipleScattering {
  rg::ImageHandle delta, scattering;
};

struct MultipleInputs {
  uint32_t order = 2;
  rg::ImageHandle transmittance, density;
  rg::ImageHandle single_rayleigh;  ///< the table's start at order 2
  rg::ImageHandle scattering;       ///< accumulated so far (order > 2)
  rg::ImageHandle previous_delta;   ///< the delta table of the previous order (order > 2)
};

class MultipleScatteringNode {
 public:
  explicit MultipleScatteringNode(core::Context& ctx);
  MultipleScattering add(rg::RenderGraph& graph, const NodeInputs& in, const MultipleInputs& inputs,
                         uint64_t cache_key) const;

 private:
  core::PipelineLayout layout_;
  core::Pipeline fp16_, fp32_;  // storage images need their format in the shader
};

}  // namespace skyglass::passes::atmosphere
