#pragma once
// Weighted blended order-independent transparency (McGuire & Bavoil 2013):
// one accumulation pass over the BLEND draws in scene order (sum of weighted
// premultiplied colour, product of 1 - alpha), one full-screen composite. The
// depth weight and why accumulation is fp32: shaders/transparency/wboit_weight.glsl.
#include "engine/core/sampler.hpp"
#include "passes/transparency/transparent_geometry.hpp"

namespace skyglass::passes {

class WboitTransparency final : public TransparencyNode {
 public:
  static constexpr VkFormat k_accumulation_format = VK_FORMAT_R32G32B32A32_SFLOAT;
  static constexpr VkFormat k_revealage_format = VK_FORMAT_R32_SFLOAT;

  explicit WboitTransparency(core::Context& ctx);
  rg::ImageHandle add(rg::RenderGraph& graph, const TransparencyInputs& in) override;

 private:
  TransparentGeometry geometry_;
  core::PipelineLayout composite_layout_;
  core::Pipeline composite_;
  core::Sampler nearest_;
};

}  // namespace skyglass::passes
