#include "engine/core/image.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "engine/core/context.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/object_counts.hpp"

namespace skyglass::core {

namespace {

VkImageCreateInfo to_vk(const ImageCreateInfo& info) {
  VkImageCreateInfo vk{};
  vk.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
  vk.imageType = info.depth > 1 ? VK_IMAGE_TYPE_3D : VK_IMAGE_TYPE_2D;
  vk.format = info.format;
  vk.extent = {info.width, info.height, info.depth};
  vk.mipLevels = info.mip_levels;
  vk.arrayLayers = info.array_layers;
  vk.samples = VK_SAMPLE_COUNT_1_BIT;
  vk.tiling = VK_IMAGE_TILING_OPTIMAL;  // linear tiling supports almost nothing useful
  vk.usage = info.usage;
  vk.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  vk.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;  // contents are written by upload or a pass
  return vk;
}

[[noreturn]] void fail(const ImageCreateInfo& info, const std::string& why) {
  char extent[64];
  std::snprintf(extent, sizeof(extent), "%ux%ux%u, %u mips, %u layers", info.width, info.height,
                info.depth, info.mip_levels, info.array_layers);
  throw std::invalid_argument("image '" + info.name + "' (" + to_string(info.format) + ", " +
                              extent + ", usage " + usage_to_string(info.usage) + "): " + why);
}

// Everything checkable before vkCreateImage, so errors name the image, not a VUID.
void validate(Context& ctx, const ImageCreateInfo& info) {
  if (info.width == 0 || info.height == 0 || info.depth == 0)
    fail(info, "width, height and depth must be >= 1");
  if (info.array_layers == 0 || info.mip_levels == 0)
    fail(info, "mip_levels and array_layers must be >= 1");
  if (info.format == VK_FORMAT_UNDEFINED) fail(info, "format is VK_FORMAT_UNDEFINED");
  if (info.usage == 0) fail(info, "usage is empty");
  if (info.depth > 1 && info.array_layers > 1) fail(info, "3D images cannot have array layers");
  const VkPhysicalDeviceLimits& limits = ctx.limits();
  const uint32_t max_dim = info.depth > 1 ? limits.maxImageDimension3D : limits.maxImageDimension2D;
  if (std::max({info.width, info.height, info.depth}) > max_dim)
    fail(info, "larger than the device limit of " + std::to_string(max_dim) +
                   " texels per side; lower the resolution");
  if (info.array_layers > limits.maxImageArrayLayers)
    fail(info, "more layers than maxImageArrayLayers (" +
                   std::to_string(limits.maxImageArrayLayers) + ")");
  const uint32_t full = full_mip_count(info.width, info.height, info.depth);
  if (info.mip_levels > full)
    fail(info, "a " + std::to_string(info.mip_levels) + "-level chain is longer than the full " +
                   std::to_string(full) + "-level chain");

  if (!ctx.has_device()) return;  // NoDevice: every format is taken as supported
  const VkImageCreateInfo vk = to_vk(info);
  VkImageFormatProperties properties;
  const VkResult r = vkGetPhysicalDeviceImageFormatProperties(
      ctx.physical_device(), vk.format, vk.imageType, vk.tiling, vk.usage, vk.flags, &properties);
  if (r == VK_ERROR_FORMAT_NOT_SUPPORTED)
    fail(info, std::string("the device '") + ctx.info().name +
                   "' does not support this format with this usage; choose another format");
  vk_check(r, "vkGetPhysicalDeviceImageFormatProperties for image '" + info.name + "'");
  if (info.width > properties.maxExtent.width || info.height > properties.maxExtent.height ||
      info.depth > properties.maxExtent.depth)
    fail(info, "larger than this format's maximum extent " +
                   std::to_string(properties.maxExtent.width) + "x" +
                   std::to_string(properties.maxExtent.height) + "x" +
                   std::to_string(properties.maxExtent.depth));
  if (info.array_layers > properties.maxArrayLayers || info.mip_levels > properties.maxMipLevels)
    fail(info, "more mips or layers than this format supports");
}

constexpr VkImageUsageFlags k_view_usages =
    VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
    VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT;

}  // namespace

uint32_t full_mip_count(uint32_t width, uint32_t height, uint32_t depth) {
  uint32_t largest = std::max({width, height, depth, 1u});
  uint32_t levels = 1;
  while (largest > 1) {
    largest /= 2;
    ++levels;
  }
  return levels;
}

Image::Image(Context& ctx, const ImageCreateInfo& info) : ctx_(&ctx), info_(info) {
  validate(ctx, info_);
  if (!ctx.has_device()) return;  // NoDevice: a description only
  create_image(ctx);
  try {
    VkMemoryRequirements requirements;
    vkGetImageMemoryRequirements(ctx.device(), image_, &requirements);
    allocation_ = ctx.memory().allocate(requirements, MemoryUsage::DeviceLocal,
                                        /*linear=*/false, info_.name);
    vk_check(vkBindImageMemory(ctx.device(), image_, allocation_.memory, allocation_.offset),
             "vkBindImageMemory '" + info_.name + "'");
    create_view(ctx);
  } catch (...) {
    release();
    throw;
  }
}

Image Image::create_aliased(Context& ctx, const ImageCreateInfo& info, VkDeviceMemory memory,
                            VkDeviceSize offset) {
  validate(ctx, info);
  const VkMemoryRequirements needed = requirements(ctx, info);
  if (needed.alignment != 0 && offset % needed.alignment != 0)
    fail(info, "aliased offset " + std::to_string(offset) + " is not a multiple of the required " +
                   std::to_string(needed.alignment) + "-byte alignment");
  Image image;
  image.ctx_ = &ctx;
  image.info_ = info;
  image.create_image(ctx);
  try {
    vk_check(vkBindImageMemory(ctx.device(), image.image_, memory, offset),
             "vkBindImageMemory (aliased) '" + info.name + "'");
    image.create_view(ctx);
  } catch (...) {
    image.release();
    throw;
  }
  return image;
}

VkMemoryRequirements Image::requirements(Context& ctx, const ImageCreateInfo& info) {
  validate(ctx, info);  // an invalid create info is a validation error here, too
  // maintenance4 (core 1.3): requirements without a throwaway VkImage.
  const VkImageCreateInfo vk = to_vk(info);
  VkDeviceImageMemoryRequirements query{};
  query.sType = VK_STRUCTURE_TYPE_DEVICE_IMAGE_MEMORY_REQUIREMENTS;
  query.pCreateInfo = &vk;
  VkMemoryRequirements2 result{};
  result.sType = VK_STRUCTURE_TYPE_MEMORY_REQUIREMENTS_2;
  vkGetDeviceImageMemoryRequirements(ctx.device(), &query, &result);
  return result.memoryRequirements;
}

void Image::create_image(Context& ctx) {
  const VkImageCreateInfo vk = to_vk(info_);
  vk_check(vkCreateImage(ctx.device(), &vk, nullptr, &image_),
           "vkCreateImage '" + info_.name + "'");
  count_created(ObjectKind::Image);
  ctx.set_debug_name(VK_OBJECT_TYPE_IMAGE, reinterpret_cast<uint64_t>(image_), info_.name);
}

void Image::create_view(Context& ctx) {
  if (!(info_.usage & k_view_usages)) return;  // a view of a transfer-only image is invalid
  VkImageViewCreateInfo view{};
  view.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
  view.image = image_;
  view.viewType = info_.depth > 1          ? VK_IMAGE_VIEW_TYPE_3D
                  : info_.array_layers > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY
                                           : VK_IMAGE_VIEW_TYPE_2D;
  view.format = info_.format;
  const VkImageAspectFlags aspect = aspect_of(info_.format);
  view.subresourceRange.aspectMask =
      (aspect & VK_IMAGE_ASPECT_DEPTH_BIT) ? VkImageAspectFlags{VK_IMAGE_ASPECT_DEPTH_BIT} : aspect;
  view.subresourceRange.levelCount = VK_REMAINING_MIP_LEVELS;
  view.subresourceRange.layerCount = VK_REMAINING_ARRAY_LAYERS;
  vk_check(vkCreateImageView(ctx.device(), &view, nullptr, &view_),
           "vkCreateImageView '" + info_.name + "'");
  count_created(ObjectKind::ImageView);
  ctx.set_debug_name(VK_OBJECT_TYPE_IMAGE_VIEW, reinterpret_cast<uint64_t>(view_),
                     info_.name + ".view");
}

VkExtent3D Image::extent(uint32_t level) const {
  return {std::max(1u, info_.width >> level), std::max(1u, info_.height >> level),
          std::max(1u, info_.depth >> level)};
}

Image::~Image() {
  release();
}

Image::Image(Image&& other) noexcept
    : ctx_(other.ctx_),
      image_(std::exchange(other.image_, VK_NULL_HANDLE)),
      view_(std::exchange(other.view_, VK_NULL_HANDLE)),
      allocation_(std::exchange(other.allocation_, Allocation{})),
      info_(std::move(other.info_)) {}

Image& Image::operator=(Image&& other) noexcept {
  if (this != &other) {
    release();
    ctx_ = other.ctx_;
    image_ = std::exchange(other.image_, VK_NULL_HANDLE);
    view_ = std::exchange(other.view_, VK_NULL_HANDLE);
    allocation_ = std::exchange(other.allocation_, Allocation{});
    info_ = std::move(other.info_);
  }
  return *this;
}

void Image::release() noexcept {
  if (!ctx_ || !ctx_->has_device()) return;
  if (view_) {
    vkDestroyImageView(ctx_->device(), view_, nullptr);
    count_destroyed(ObjectKind::ImageView);
  }
  if (image_) {
    vkDestroyImage(ctx_->device(), image_, nullptr);
    count_destroyed(ObjectKind::Image);
  }
  view_ = VK_NULL_HANDLE;
  image_ = VK_NULL_HANDLE;
  try {
    ctx_->memory().free(allocation_);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "[memory] error freeing image '%s': %s\n", info_.name.c_str(), e.what());
  }
  allocation_ = {};
}

}  // namespace skyglass::core
