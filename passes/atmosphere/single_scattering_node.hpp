#pragma once
// Single scattering node: Rayleigh and Mie single scattering S1(r, mu, mu_s, nu),
// without phase functions. Reads transmittance; writes the persistent
// "atmosphere.single_rayleigh" and "atmosphere.single_mie" tables. The Mie table is
// one of the renderer's outputs as it is; single Rayleigh seeds the scattering table.
#include "engine/core/pipeline.hpp"
#include "passes/atmosphere/atmosphere_node.hpp"

namespace skyglass::passes::atmosphere {

struct SingleScattering {
  rg::ImageHandle rayleigh, mie;
};

class SingleScatteringNode {
 public:
  explicit SingleScatteringNode(core::Context& ctx);
  SingleScattering add(rg::RenderGraph& graph, const NodeInputs& in, rg::ImageHandle transmittance,
                       uint64_t cache_key) const;

 private:
  core::PipelineLayout layout_;
  core::Pipeline fp16_, fp32_;  // storage images need their format in the shader
};

}  // namespace skyglass::passes::atmosphere
