#pragma once
// The opaque geometry a G-buffer pass draws: GPU buffers plus one entry per
// draw. Built by the renderer from a loaded scene; passes only read it.
#include <glm/glm.hpp>
#include <vulkan/vulkan_core.h>

#include <cstdint>
#include <vector>

namespace skyglass::passes {

struct DrawItem {
  glm::mat4 world{1.0f};
  uint32_t first_index = 0;
  uint32_t index_count = 0;
  int32_t vertex_offset = 0;
  uint32_t material = 0;
  bool flips_winding = false;  ///< mirrored transform: front faces are clockwise
  bool double_sided = false;   ///< no back-face culling
  VkImageView base_color_view = VK_NULL_HANDLE;  ///< always valid (a white texture when absent)
  VkSampler base_color_sampler = VK_NULL_HANDLE;
};

struct DrawList {
  std::vector<DrawItem> items;
};

}  // namespace skyglass::passes
