#pragma once
// A VkImage (optimal tiling) with one view over the whole image. Owns its memory,
// or is bound to memory the caller owns (create_aliased, for transient aliasing).
// Creation checks extents, device limits and format support first, so a bad
// request fails with the image's name instead of a validation error or a crash.
#include <vulkan/vulkan_core.h>

#include <cstdint>
#include <string>

#include "engine/core/formats.hpp"
#include "engine/core/memory.hpp"

namespace skyglass::core {

class Context;

struct ImageCreateInfo {
  uint32_t width = 1, height = 1, depth = 1, mip_levels = 1, array_layers = 1;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkImageUsageFlags usage = 0;
  std::string name;
};

/// Mip levels of a full chain for this extent: floor(log2(max(w, h, d))) + 1.
uint32_t full_mip_count(uint32_t width, uint32_t height, uint32_t depth = 1);

class Image {
 public:
  Image() = default;
  /// Throws std::invalid_argument (bad extents, unsupported format/usage, over limits)
  /// or VulkanError, naming the image.
  Image(Context& ctx, const ImageCreateInfo& info);
  /// Bound at `offset` of `memory`, which the caller owns and must keep alive.
  static Image create_aliased(Context& ctx, const ImageCreateInfo& info, VkDeviceMemory memory,
                              VkDeviceSize offset);
  /// Memory the image would need, without creating it (vkGetDeviceImageMemoryRequirements).
  static VkMemoryRequirements requirements(Context& ctx, const ImageCreateInfo& info);

  ~Image();
  Image(Image&& other) noexcept;
  Image& operator=(Image&& other) noexcept;
  Image(const Image&) = delete;
  Image& operator=(const Image&) = delete;

  VkImage handle() const { return image_; }
  /// 2D, 2D_ARRAY (layers > 1) or 3D (depth > 1) over all mips. Null when the usage
  /// allows no view (transfer-only images). Depth-stencil formats view the depth aspect
  /// only, since a sampled view may have one aspect.
  VkImageView view() const { return view_; }
  VkFormat format() const { return info_.format; }
  VkExtent3D extent() const { return {info_.width, info_.height, info_.depth}; }
  /// Extent of mip `level` (each dimension halves, never below 1).
  VkExtent3D extent(uint32_t level) const;
  uint32_t mip_levels() const { return info_.mip_levels; }
  uint32_t array_layers() const { return info_.array_layers; }
  VkImageAspectFlags aspect() const { return aspect_of(info_.format); }
  VkImageUsageFlags usage() const { return info_.usage; }
  const ImageCreateInfo& info() const { return info_; }
  const std::string& name() const { return info_.name; }
  /// Invalid for aliased images.
  const Allocation& allocation() const { return allocation_; }

 private:
  void create_image(Context& ctx);
  void create_view(Context& ctx);
  void release() noexcept;

  Context* ctx_ = nullptr;
  VkImage image_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
  Allocation allocation_;  // invalid when aliased
  ImageCreateInfo info_;
};

}  // namespace skyglass::core
