#pragma once
// One scene draw as gbuffer.vert and the passes that share it record it: push
// constants, culling, winding and the indexed draw.
#include "engine/core/descriptors.hpp"
#include "passes/draw_list.hpp"
#include "shaders/shared/gpu_types.hpp"

namespace skyglass::passes {

/// `draw_index` is the draw's position in its list (transparency tie-breaks and debugging);
/// `technique_word` is a pass's own per-draw value (inferred transparency: the stipple slot).
inline gpu::DrawConstants draw_constants(const DrawItem& item, uint32_t draw_index, uint32_t technique_word = 0) {
  gpu::DrawConstants c{};
  c.world = item.world;
  const glm::mat3 normal = glm::transpose(glm::inverse(glm::mat3(item.world)));
  // Rows of the normal matrix (the shader rebuilds it with transpose()).
  c.normal_row0 = glm::vec4(normal[0][0], normal[1][0], normal[2][0], 0.0f);
  c.normal_row1 = glm::vec4(normal[0][1], normal[1][1], normal[2][1], 0.0f);
  c.normal_row2 = glm::vec4(normal[0][2], normal[1][2], normal[2][2], 0.0f);
  c.material = glm::uvec4(item.material, draw_index, technique_word, 0);
  return c;
}

/// Pushes the draw's constants, sets its culling and winding, and draws it.
/// Descriptors must already be pushed.
inline void record_scene_draw(VkCommandBuffer cmd, const core::PipelineLayout& layout, const DrawItem& item,
                              uint32_t draw_index, uint32_t technique_word = 0) {
  const gpu::DrawConstants constants = draw_constants(item, draw_index, technique_word);
  vkCmdPushConstants(cmd, layout.handle(), layout.push_constant_stages(), 0, sizeof(constants), &constants);
  // glTF front faces are counter-clockwise; a mirrored transform reverses them.
  vkCmdSetCullMode(cmd, item.double_sided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT);
  // The projection's y flip and Vulkan's y-down framebuffer cancel, so glTF's
  // counter-clockwise front faces stay counter-clockwise (Vulkan spec 28.7.1).
  vkCmdSetFrontFace(cmd, item.flips_winding ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE);
  vkCmdDrawIndexed(cmd, item.index_count, 1, item.first_index, item.vertex_offset, 0);
}

}  // namespace skyglass::passes
