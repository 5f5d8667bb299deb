#pragma once
// Direct irradiance node: the sun's irradiance on a horizontal surface,
// E_direct(r, mu_s), which lights the first ground bounce of the density step.
// Reads transmittance; writes the persistent "atmosphere.direct_irradiance".
// (The renderer's irradiance table holds the sky only: the sun term is analytic.)
#include "engine/core/pipeline.hpp"
#include "passes/atmosphere/atmosphere_node.hpp"

namespace skyglass::passes::atmosphere {

class DirectIrradianceNode {
 public:
  explicit DirectIrradianceNode(core::Context& ctx);
  rg::ImageHandle add(rg::RenderGraph& graph, const NodeInputs& in, rg::ImageHandle transmittance,
                      uint64_t cache_key) const;

 private:
  core::PipelineLayout layout_;
  core::Pipeline pipeline_;
};

}  // namespace skyglass::passes::atmosphere
