#pragma once
// Inferred lighting (Kircher & Lawrance 2009) as a transparency technique:
//   inferred.clear     counters := 0
//   inferred.depth     the opaque depth at lighting resolution (farthest per texel)
//   inferred.gbuffer   BLEND draws into a lighting-resolution G-buffer, each draw
//                      in one of 3 stipple slots (one texel of every 2x2 quad)
//   inferred.lighting  per G-buffer texel, the fogged radiance as intercept + albedo x
//                      slope (the shared lighting functions, inferred_lighting.frag)
//   inferred.material  BLEND draws again at output resolution, back to front, each
//                      fragment's intercept and slope reconstructed from its slot's
//                      texels by discontinuity-sensitive filtering and applied to its
//                      full-resolution base colour, blended "over" the opaque
// The opaque keeps its full-resolution deferred lighting. Slots go by the
// back-to-front rank of the draws (rank mod 3), so any 3 draws adjacent in depth
// have distinct slots; where two surfaces of one slot overlap, the nearer keeps
// the texels and the farther one's fragments are dropped and counted
// (stats().lost): a 4th layer, or two overlapping layers of one slot.
// docs/transparency.md gives the error bounds.
#include "engine/core/buffer.hpp"
#include "engine/core/sampler.hpp"
#include "passes/transparency/transparent_geometry.hpp"

#include <span>

namespace skyglass::passes {

/// The inferred technique's knob:
///   inferred-lighting-scale  output pixels per lighting texel and axis (1, 2 or 4): its
///                            G-buffer and lighting run at 1, 1/2 or 1/4 of the output resolution
/// Figure (TransparencyStats::figures): "borrowed", fragments lit from the wider DSF search window.
std::span<const KnobSpec> inferred_knobs();

class InferredTransparency final : public TransparencyNode {
 public:
  static constexpr VkFormat k_albedo_format = VK_FORMAT_R16G16B16A16_SFLOAT;
  static constexpr VkFormat k_dsf_format = VK_FORMAT_R32G32_UINT;  ///< distance bits, id
  static constexpr VkFormat k_lighting_format = VK_FORMAT_R32G32B32A32_SFLOAT;  ///< intercept, slope

  /// `lighting_scale`: 1, 2 or 4 output pixels per lighting texel and axis
  /// (std::invalid_argument for another).
  InferredTransparency(core::Context& ctx, uint32_t lighting_scale);
  /// From resolved knob values (technique_registry.hpp resolve_knobs).
  InferredTransparency(core::Context& ctx, const KnobValues& knobs);

  rg::ImageHandle add(rg::RenderGraph& graph, const TransparencyInputs& in) override;
  bool after_frame() override;
  std::string summary() const override;

  /// Stipple slot of each draw (by draw index) for a camera position.
  static std::vector<uint32_t> stipple_slots(const DrawList& draws, const glm::vec3& camera_position);
  /// The lighting resolution of an output size.
  uint32_t lighting_size(uint32_t output) const { return (output + scale_ - 1) / scale_; }

 private:
  uint32_t scale_;
  TransparentGeometry gbuffer_, material_;
  core::PipelineLayout depth_layout_, plain_layout_, atmosphere_layout_;
  core::Pipeline depth_, plain_, atmosphere_;
  core::Sampler nearest_;
  core::Buffer counters_;
  uint64_t image_bytes_ = 0;  ///< the frame's G-buffer, depth and lighting images
};

}  // namespace skyglass::passes
