#include "engine/core/transfer.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

#include "engine/core/barriers.hpp"
#include "engine/core/context.hpp"

namespace skyglass::core {

namespace {

// Whatever the caller does next (sample, attach, copy, host read) sees our writes.
constexpr VkPipelineStageFlags2 k_any_stage = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
constexpr VkAccessFlags2 k_any_access = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;

// Buffer<->image copies address one aspect; for depth formats that is depth.
VkImageAspectFlags copy_aspect(const Image& image) {
  return is_depth_format(image.format()) ? VkImageAspectFlags{VK_IMAGE_ASPECT_DEPTH_BIT}
                                         : image.aspect();
}

uint32_t copy_texel_size(const Image& image) {
  switch (image.format()) {
    case VK_FORMAT_D16_UNORM_S8_UINT: return 2;
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT: return 4;
    default: return format_texel_size(image.format());
  }
}

void require_usage(const Image& image, VkImageUsageFlags usage, const char* why) {
  if ((image.usage() & usage) != usage)
    throw std::invalid_argument("image '" + image.name() + "' needs " + usage_to_string(usage) +
                                " usage " + why);
}

}  // namespace

void upload_buffer(Context& ctx, const Buffer& dst, std::span<const std::byte> data,
                   VkDeviceSize dst_offset) {
  if (data.empty()) return;
  if (dst_offset > dst.size() || data.size() > dst.size() - dst_offset)
    throw std::out_of_range("upload to buffer '" + dst.name() +
                            "': " + std::to_string(data.size()) + " bytes at offset " +
                            std::to_string(dst_offset) + " overflow its " +
                            std::to_string(dst.size()) + " bytes");
  if (dst.mapped()) {
    // Coherent mapping: the next vkQueueSubmit makes host writes visible to the device.
    std::memcpy(static_cast<std::byte*>(dst.mapped()) + dst_offset, data.data(), data.size());
    return;
  }
  if (!(dst.usage() & VK_BUFFER_USAGE_TRANSFER_DST_BIT))
    throw std::invalid_argument("upload to buffer '" + dst.name() +
                                "': it is not host-visible and lacks TRANSFER_DST usage");
  Buffer staging(ctx, data.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::Upload,
                 dst.name() + ".staging");
  std::memcpy(staging.mapped(), data.data(), data.size());
  ctx.immediate([&](VkCommandBuffer cmd) {
    const VkBufferCopy region{0, dst_offset, data.size()};
    vkCmdCopyBuffer(cmd, staging.handle(), dst.handle(), 1, &region);
    const VkBufferMemoryBarrier2 after = buffer_barrier(dst.handle(), VK_PIPELINE_STAGE_2_COPY_BIT,
                                                        VK_ACCESS_2_TRANSFER_WRITE_BIT, k_any_stage, k_any_access,
                                                        dst_offset, data.size());
    barrier(cmd, {}, std::span(&after, 1));
  });
}

std::vector<std::byte> read_buffer(Context& ctx, const Buffer& src, VkDeviceSize offset,
                                   VkDeviceSize size) {
  if (offset > src.size())
    throw std::out_of_range("read of buffer '" + src.name() + "': offset beyond its size");
  if (size == VK_WHOLE_SIZE) size = src.size() - offset;
  if (size > src.size() - offset)
    throw std::out_of_range("read of buffer '" + src.name() + "': " + std::to_string(size) +
                            " bytes at offset " + std::to_string(offset) + " overflow its " +
                            std::to_string(src.size()) + " bytes");
  std::vector<std::byte> out(size);
  if (size == 0) return out;
  // Make every earlier device write visible to the host before reading the mapping.
  VkMemoryBarrier2 to_host{};
  to_host.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2;
  to_host.srcStageMask = k_any_stage;
  to_host.srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT;
  to_host.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
  to_host.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
  if (src.mapped()) {
    ctx.immediate([&](VkCommandBuffer cmd) { barrier(cmd, {}, {}, std::span(&to_host, 1)); });
    std::memcpy(out.data(), static_cast<const std::byte*>(src.mapped()) + offset, size);
    return out;
  }
  if (!(src.usage() & VK_BUFFER_USAGE_TRANSFER_SRC_BIT))
    throw std::invalid_argument("read of buffer '" + src.name() +
                                "': it is not host-visible and lacks TRANSFER_SRC usage");
  Buffer readback(ctx, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback,
                  src.name() + ".readback");
  ctx.immediate([&](VkCommandBuffer cmd) {
    VkMemoryBarrier2 before{};
    before.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2;
    before.srcStageMask = k_any_stage;
    before.srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT;
    before.dstStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    before.dstAccessMask = VK_ACCESS_2_TRANSFER_READ_BIT;
    barrier(cmd, {}, {}, std::span(&before, 1));
    const VkBufferCopy region{offset, 0, size};
    vkCmdCopyBuffer(cmd, src.handle(), readback.handle(), 1, &region);
    barrier(cmd, {}, {}, std::span(&to_host, 1));
  });
  std::memcpy(out.data(), readback.mapped(), size);
  return out;
}

void upload_image(Context& ctx, const Image& dst, std::span<const std::byte> level0,
                  VkImageLayout final_layout, bool generate_mips) {
  if (final_layout == VK_IMAGE_LAYOUT_UNDEFINED || final_layout == VK_IMAGE_LAYOUT_PREINITIALIZED)
    throw std::invalid_argument("upload to image '" + dst.name() +
                                "': the final layout cannot be UNDEFINED or PREINITIALIZED");
  if (has_stencil(dst.format()))
    throw std::invalid_argument("upload to image '" + dst.name() + "': " + to_string(dst.format()) +
                                " has stencil; upload is color/depth only");
  require_usage(dst, VK_IMAGE_USAGE_TRANSFER_DST_BIT, "to be uploaded");
  const VkExtent3D extent = dst.extent();
  const uint32_t layers = dst.array_layers();
  const VkDeviceSize expected =
      VkDeviceSize{extent.width} * extent.height * extent.depth * layers * copy_texel_size(dst);
  if (level0.size() != expected)
    throw std::invalid_argument(
        "upload to image '" + dst.name() + "': got " + std::to_string(level0.size()) +
        " bytes, mip 0 of " + std::to_string(extent.width) + "x" + std::to_string(extent.height) +
        "x" + std::to_string(extent.depth) + " x " + std::to_string(layers) + " layers of " +
        to_string(dst.format()) + " is " + std::to_string(expected));
  const uint32_t mips = dst.mip_levels();
  const bool blit = generate_mips && mips > 1;
  VkFilter filter = VK_FILTER_LINEAR;
  if (blit) require_usage(dst, VK_IMAGE_USAGE_TRANSFER_SRC_BIT, "to generate mips");
  if (blit && ctx.has_device()) {  // NoDevice has no format properties (and uploads nothing)
    VkFormatProperties fp;
    vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), dst.format(), &fp);
    constexpr VkFormatFeatureFlags blit_bits =
        VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT;
    if ((fp.optimalTilingFeatures & blit_bits) != blit_bits)
      throw std::invalid_argument("image '" + dst.name() + "': " + to_string(dst.format()) +
                                  " cannot be blitted on this device, so mips cannot be generated");
    // Integer and some float formats only filter with NEAREST.
    if (!(fp.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT))
      filter = VK_FILTER_NEAREST;
  }

  Buffer staging(ctx, level0.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::Upload,
                 dst.name() + ".staging");
  std::memcpy(staging.mapped(), level0.data(), level0.size());

  ctx.immediate([&](VkCommandBuffer cmd) {
    // Old contents are discarded (UNDEFINED): the whole image is rewritten or regenerated.
    // MEMORY_WRITE in the first scope orders the transition after earlier writes (no WAW).
    const VkImageMemoryBarrier2 to_dst = image_barrier(
        dst, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, k_any_stage,
        VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
        VK_ACCESS_2_TRANSFER_WRITE_BIT, 0, mips, 0, layers);
    barrier(cmd, std::span(&to_dst, 1));

    VkBufferImageCopy region{};
    region.imageSubresource = {copy_aspect(dst), 0, 0, layers};
    region.imageExtent = extent;
    vkCmdCopyBufferToImage(cmd, staging.handle(), dst.handle(),
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);

    if (!blit) {
      const VkImageMemoryBarrier2 to_final =
          image_barrier(dst, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, final_layout,
                        VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                        k_any_stage, k_any_access, 0, mips, 0, layers);
      barrier(cmd, std::span(&to_final, 1));
      return;
    }
    // Each level is blitted from the one above, which first becomes a blit source.
    for (uint32_t level = 1; level < mips; ++level) {
      const VkImageMemoryBarrier2 src_ready = image_barrier(
          dst, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
          VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
          VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT, level - 1, 1, 0, layers);
      barrier(cmd, std::span(&src_ready, 1));
      const VkExtent3D a = dst.extent(level - 1), b = dst.extent(level);
      VkImageBlit region_blit{};
      region_blit.srcSubresource = {dst.aspect(), level - 1, 0, layers};
      region_blit.srcOffsets[1] = {static_cast<int32_t>(a.width), static_cast<int32_t>(a.height),
                                   static_cast<int32_t>(a.depth)};
      region_blit.dstSubresource = {dst.aspect(), level, 0, layers};
      region_blit.dstOffsets[1] = {static_cast<int32_t>(b.width), static_cast<int32_t>(b.height),
                                   static_cast<int32_t>(b.depth)};
      vkCmdBlitImage(cmd, dst.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, dst.handle(),
                     VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region_blit, filter);
    }
    // Levels 0..n-2 were blit sources, level n-1 the last destination.
    const VkImageMemoryBarrier2 to_final[2] = {
        image_barrier(dst, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, final_layout,
                      VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_NONE, k_any_stage, k_any_access, 0,
                      mips - 1, 0, layers),
        image_barrier(dst, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, final_layout,
                      VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, k_any_stage,
                      k_any_access, mips - 1, 1, 0, layers),
    };
    barrier(cmd, to_final);
  });
}

std::vector<std::byte> read_image(Context& ctx, const Image& src, VkImageLayout current_layout,
                                  uint32_t mip, uint32_t layer) {
  if (current_layout == VK_IMAGE_LAYOUT_UNDEFINED ||
      current_layout == VK_IMAGE_LAYOUT_PREINITIALIZED)
    throw std::invalid_argument("read of image '" + src.name() +
                                "': its layout is UNDEFINED, so it holds no defined texels");
  if (mip >= src.mip_levels() || layer >= src.array_layers())
    throw std::out_of_range("read of image '" + src.name() + "': mip " + std::to_string(mip) +
                            " layer " + std::to_string(layer) + " out of " +
                            std::to_string(src.mip_levels()) + " mips, " +
                            std::to_string(src.array_layers()) + " layers");
  require_usage(src, VK_IMAGE_USAGE_TRANSFER_SRC_BIT, "to be read back");
  const VkExtent3D extent = src.extent(mip);
  const VkDeviceSize size =
      VkDeviceSize{extent.width} * extent.height * extent.depth * copy_texel_size(src);
  Buffer readback(ctx, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback,
                  src.name() + ".readback");
  // Even from GENERAL: copying out of GENERAL draws a performance warning.
  const bool transition = current_layout != VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  const VkImageLayout copy_layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;

  ctx.immediate([&](VkCommandBuffer cmd) {
    // Prior writes in any stage become visible to the copy.
    const VkImageMemoryBarrier2 before = image_barrier(
        src, current_layout, copy_layout, k_any_stage, VK_ACCESS_2_MEMORY_WRITE_BIT,
        VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT, mip, 1, layer, 1);
    barrier(cmd, std::span(&before, 1));
    VkBufferImageCopy region{};
    region.imageSubresource = {copy_aspect(src), mip, layer, 1};
    region.imageExtent = extent;
    vkCmdCopyImageToBuffer(cmd, src.handle(), copy_layout, readback.handle(), 1, &region);

    const VkBufferMemoryBarrier2 to_host =
        buffer_barrier(readback.handle(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    // Back to the caller's layout; the copy only read, so an execution dependency suffices.
    const VkImageMemoryBarrier2 after =
        image_barrier(src, copy_layout, current_layout, VK_PIPELINE_STAGE_2_COPY_BIT,
                      VK_ACCESS_2_NONE, k_any_stage, k_any_access, mip, 1, layer, 1);
    barrier(cmd, transition ? std::span(&after, 1) : std::span<const VkImageMemoryBarrier2>{},
            std::span(&to_host, 1));
  });
  std::vector<std::byte> out(size);
  std::memcpy(out.data(), readback.mapped(), size);
  return out;
}

}  // namespace skyglass::core
