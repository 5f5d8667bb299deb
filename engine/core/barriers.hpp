#pragma once
// Synchronization2 barriers for code that records its own commands outside the
// render graph (uploads, readbacks, probes in tests). The graph derives its own
// barriers (rendergraph/compile_barriers); these are for everything else.
#include <vulkan/vulkan_core.h>

#include <cstdint>
#include <span>

namespace skyglass::core {

class Image;

/// One vkCmdPipelineBarrier2 with the given image, buffer and global barriers.
void barrier(VkCommandBuffer cmd, std::span<const VkImageMemoryBarrier2> images,
             std::span<const VkBufferMemoryBarrier2> buffers = {}, std::span<const VkMemoryBarrier2> memory = {});

/// A layout transition and dependency of mips [base_mip, base_mip + mip_count)
/// and layers [base_layer, base_layer + layer_count) of `image` (its aspect), on
/// one queue (no ownership transfer).
VkImageMemoryBarrier2 image_barrier(const Image& image, VkImageLayout from, VkImageLayout to,
                                    VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                                    VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access, uint32_t base_mip,
                                    uint32_t mip_count, uint32_t base_layer, uint32_t layer_count);

/// A dependency on bytes [offset, offset + size) of `buffer`, on one queue.
VkBufferMemoryBarrier2 buffer_barrier(VkBuffer buffer, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                                      VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access,
                                      VkDeviceSize offset = 0, VkDeviceSize size = VK_WHOLE_SIZE);

}  // namespace skyglass::core
