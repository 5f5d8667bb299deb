#pragma once
// Synchronous uploads and readbacks through staging buffers, for assets, LUT
// inputs and tests. Each call records one command buffer with synchronization2
// barriers, submits it and waits: simple and correct, not for per-frame streaming.
#include <cstddef>
#include <span>
#include <vector>

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"

namespace skyglass::core {

class Context;

/// Writes `data` at `dst_offset`. Host-visible buffers are written through their mapping;
/// others need TRANSFER_DST usage. Afterwards the data is visible to every later command.
void upload_buffer(Context& ctx, const Buffer& dst, std::span<const std::byte> data,
                   VkDeviceSize dst_offset = 0);

/// `size` bytes at `offset` (VK_WHOLE_SIZE = to the end), after all prior GPU work.
/// Non-mapped buffers need TRANSFER_SRC usage.
std::vector<std::byte> read_buffer(Context& ctx, const Buffer& src, VkDeviceSize offset = 0,
                                   VkDeviceSize size = VK_WHOLE_SIZE);

/// Uploads mip 0 (all layers / depth slices, tightly packed, layer after layer) and
/// leaves every mip in `final_layout` (typically SHADER_READ_ONLY_OPTIMAL). With
/// `generate_mips`, the other mips are linear blits of the one above (needs TRANSFER_SRC
/// usage and a blittable format); without, their contents are undefined.
void upload_image(Context& ctx, const Image& dst, std::span<const std::byte> level0,
                  VkImageLayout final_layout, bool generate_mips);

/// Tightly packed texels of (`mip`, `layer`), all depth slices for 3D images. The image
/// must be in `current_layout` and is returned to it. Needs TRANSFER_SRC usage; depth-stencil
/// formats return the depth aspect.
std::vector<std::byte> read_image(Context& ctx, const Image& src, VkImageLayout current_layout,
                                  uint32_t mip = 0, uint32_t layer = 0);

}  // namespace skyglass::core
