#pragma once
// Tonemap/output pass: exposure, ACES fitted curve, sRGB encoding.
// Reads: linear HDR radiance. Writes: an RGBA8 image whose bytes are the PNG's.
#include "engine/core/pipeline.hpp"
#include "engine/core/sampler.hpp"
#include "rendergraph/graph.hpp"

namespace skyglass::passes {

class TonemapPass {
 public:
  static constexpr VkFormat k_output_format = VK_FORMAT_R8G8B8A8_UNORM;

  explicit TonemapPass(core::Context& ctx);
  rg::ImageHandle add(rg::RenderGraph& graph, rg::ImageHandle hdr, float exposure, uint32_t width,
                      uint32_t height) const;

 private:
  core::PipelineLayout layout_;
  core::Pipeline pipeline_;
  core::Sampler nearest_;
};

}  // namespace skyglass::passes
