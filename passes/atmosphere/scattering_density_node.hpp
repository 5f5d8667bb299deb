#pragma once
// Scattering density node (one per order k >= 2): J_k, the order-(k-1) radiance
// from every direction (sky and ground bounce) scattered towards each texel's
// direction, on the density grid (LutSettings::density). Reads transmittance,
// single scattering (k = 2) or the previous multiple delta (k > 2), and the
// previous ground irradiance; writes the persistent "atmosphere.scattering_density".
#include "engine/core/pipeline.hpp"
#include "passes/atmosphere/atmosphere_node.hpp"

namespace skyglass::passes::atmosphere {

struct DensityInputs {
  uint32_t order = 2;
  rg::ImageHandle transmittance;
  rg::ImageHandle single_rayleigh, single_mie;  ///< read when order == 2
  rg::ImageHandle previous_multiple;            ///< read when order > 2
  rg::ImageHandle previous_irradiance;          ///< direct irradiance when order == 2
  rg::ImageHandle target;                       ///< the density table of the previous order (invalid: declare it)
};

class ScatteringDensityNode {
 public:
  explicit ScatteringDensityNode(core::Context& ctx);
  rg::ImageHandle add(rg::RenderGraph& graph, const NodeInputs& in, const DensityInputs& inputs,
                      uint64_t cache_key) const;

 private:
  core::PipelineLayout layout_;
  core::Pipeline pipeline_;
};

}  // namespace skyglass::passes::atmosphere
