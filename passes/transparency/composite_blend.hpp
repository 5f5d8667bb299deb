#pragma once
// Blend state of the resolve/composite passes: they output the transparent
// layers' colour C and their total transmittance T, and the hardware computes
// dst = C + T * dst over the lit opaque image; the alpha channel keeps dst.
#include "engine/core/pipeline.hpp"

namespace skyglass::passes {

inline VkPipelineColorBlendAttachmentState blend_under_transmittance() {
  VkPipelineColorBlendAttachmentState s = core::blend_disabled();
  s.blendEnable = VK_TRUE;
  s.srcColorBlendFactor = VK_BLEND_FACTOR_ONE;
  s.dstColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
  s.colorBlendOp = VK_BLEND_OP_ADD;
  s.srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO;
  s.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
  s.alphaBlendOp = VK_BLEND_OP_ADD;
  return s;
}

}  // namespace skyglass::passes
