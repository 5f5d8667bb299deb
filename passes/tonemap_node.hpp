#pragma once
// Tonemap/output pass: exposure, ACES fitted curve, sRGB encoding.
// Reads: linear HDR radiance and the exposure buffer. Writes: an RGBA8 image whose bytes are the PNG's.
#include "engine/core/pipeline.hpp"
#include "engine/core/sampler.hpp"
#include "rendergraph/graph.hpp"

#include <glm/glm.hpp>

namespace skyglass::passes {

class TonemapNode {
 public:
  static constexpr VkFormat k_output_format = VK_FORMAT_R8G8B8A8_UNORM;

  explicit TonemapNode(core::Context& ctx);
  /// `exposure` is the exposure pass's buffer; `channel_scale` converts the
  /// lighting's units to photometric linear RGB (1 for the plain mode).
  rg::ImageHandle add(rg::RenderGraph& graph, rg::ImageHandle hdr, rg::BufferHandle exposure, glm::vec3 channel_scale,
                      uint32_t width, uint32_t height) const;

 private:
  core::PipelineLayout layout_;
  core::Pipeline pipeline_;
  core::Sampler nearest_;
};

}  // namespace skyglass::passes
