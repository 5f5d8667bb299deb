#pragma once
// Spectral projection node (LutSettings::wavelengths > 3): adds one band's
// scattering, single-Mie and sky-irradiance tables, each texel projected onto
// the renderer's three channels by a 3 x 3 block of the colour-preserving
// projection (engine/atmosphere/spectrum.hpp), to running sums: linear RGBA32F
// "atmosphere.spectral_sum.*" for the 4D tables (partial sums can be negative),
// the output "atmosphere.irradiance" itself for the irradiance. The first band
// overwrites, the others read-modify-write (so the graph orders the bands), and
// the last writes the persistent outputs "atmosphere.scattering" and
// "atmosphere.single_mie", clamped at zero and encoded.
#include "engine/atmosphere/atmosphere_parameters.hpp"
#include "engine/core/pipeline.hpp"
#include "passes/atmosphere/atmosphere_node.hpp"

#include <array>

namespace skyglass::passes::atmosphere {

struct ProjectedTables {
  rg::ImageHandle sum_scattering, sum_single_mie;  ///< partial sums (linear RGBA32F)
  rg::ImageHandle scattering, single_mie;          ///< outputs (after the last band)
  rg::ImageHandle irradiance;                      ///< partial sums, the output after the last band
};

struct BandTables {
  rg::ImageHandle scattering, single_mie, irradiance;
  /// weights[c][i]: channel c's weight of the band's wavelength i.
  std::array<atmo::Rgb, 3> weights;
};

class SpectralProjectionNode {
 public:
  explicit SpectralProjectionNode(core::Context& ctx);
  /// `sum`: the outputs of the previous band's projection (ignored for band 0).
  ProjectedTables add(rg::RenderGraph& graph, const NodeInputs& in, uint32_t band, bool last,
                      const BandTables& tables, const ProjectedTables& sum, uint64_t cache_key) const;

 private:
  core::PipelineLayout accumulate_layout_, finish_layout_, irradiance_layout_;
  core::Pipeline accumulate_fp16_, accumulate_fp32_, finish_fp16_, finish_fp32_, irradiance_;
};

}  // namespace skyglass::passes::atmosphere
