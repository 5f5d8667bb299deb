#pragma once
// Small helpers for passes that draw with dynamic rendering.
#include <vulkan/vulkan_core.h>

#include <cstdint>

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

/// Sets a full-image viewport (y down, depth 0..1) and scissor.
inline void set_viewport(VkCommandBuffer cmd, uint32_t width, uint32_t height) {
  VkViewport viewport{0.0f, 0.0f, static_cast<float>(width), static_cast<float>(height), 0.0f, 1.0f};
  VkRect2D scissor{{0, 0}, {width, height}};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

}  // namespace skyglass::passes
