#pragma once
// Push constants of one scene draw (gbuffer.vert and the passes that share it).
#include "passes/draw_list.hpp"
#include "shaders/shared/gpu_types.hpp"

namespace skyglass::passes {

/// `draw_index` is the draw's position in its list (transparency tie-breaks and debugging).
inline gpu::DrawConstants draw_constants(const DrawItem& item, uint32_t draw_index) {
  gpu::DrawConstants c{};
  c.world = item.world;
  const glm::mat3 normal = glm::transpose(glm::inverse(glm::mat3(item.world)));
  // Rows of the normal matrix (the shader rebuilds it with transpose()).
  c.normal_row0 = glm::vec4(normal[0][0], normal[1][0], normal[2][0], 0.0f);
  c.normal_row1 = glm::vec4(normal[0][1], normal[1][1], normal[2][1], 0.0f);
  c.normal_row2 = glm::vec4(normal[0][2], normal[1][2], normal[2][2], 0.0f);
  c.material = glm::uvec4(item.material, draw_index, 0, 0);
  return c;
}

}  // namespace skyglass::passes
