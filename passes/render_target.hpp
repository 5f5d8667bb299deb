#pragma once
// Small helpers for passes that draw with dynamic rendering.
#include "engine/core/sampler.hpp"

#include <vulkan/vulkan_core.h>

#include <cstdint>
#include <span>

namespace skyglass::passes {

inline VkRenderingAttachmentInfo color_attachment(VkImageView view, bool clear, VkClearColorValue value = {}) {
  VkRenderingAttachmentInfo a{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  a.imageView = view;
  a.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  a.loadOp = clear ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  a.clearValue.color = value;
  return a;
}

/// A color attachment whose contents are kept and blended onto.
inline VkRenderingAttachmentInfo blend_attachment(VkImageView view) {
  VkRenderingAttachmentInfo a = color_attachment(view, false);
  a.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  return a;
}

/// Sets a full-image viewport (y down, depth 0..1) and scissor.
inline void set_viewport(VkCommandBuffer cmd, uint32_t width, uint32_t height) {
  VkViewport viewport{0.0f, 0.0f, static_cast<float>(width), static_cast<float>(height), 0.0f, 1.0f};
  VkRect2D scissor{{0, 0}, {width, height}};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

/// Begins dynamic rendering of a full-screen pass into `colors` (and `depth`, if
/// given: e.g. a depth buffer read only to pick pixels by the depth test) and sets
/// the dynamic state every full-screen triangle draw needs.
inline void begin_fullscreen(VkCommandBuffer cmd, std::span<const VkRenderingAttachmentInfo> colors, uint32_t width,
                             uint32_t height, const VkRenderingAttachmentInfo* depth = nullptr) {
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, {width, height}};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = static_cast<uint32_t>(colors.size());
  rendering.pColorAttachments = colors.data();
  rendering.pDepthAttachment = depth;
  vkCmdBeginRendering(cmd, &rendering);
  set_viewport(cmd, width, height);
  vkCmdSetCullMode(cmd, VK_CULL_MODE_NONE);
  vkCmdSetFrontFace(cmd, VK_FRONT_FACE_COUNTER_CLOCKWISE);
}

/// Point sampling with clamped edges: how passes read other passes' images texel by texel.
inline core::Sampler nearest_clamp_sampler(core::Context& ctx) {
  return core::Sampler(ctx, VK_FILTER_NEAREST, VK_FILTER_NEAREST, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                       VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                       VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, 0.0f);
}

}  // namespace skyglass::passes
