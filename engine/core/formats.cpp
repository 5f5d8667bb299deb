#include "engine/core/formats.hpp"

#include <stdexcept>
#include <string>

namespace skyglass::core {

namespace {
struct FormatFacts {
  VkFormat format;
  const char* name;
  uint32_t size;
};
#define SKYGLASS_FORMAT(f, bytes) \
  { VK_FORMAT_##f, "VK_FORMAT_" #f, bytes }
constexpr FormatFacts k_formats[] = {
    SKYGLASS_FORMAT(R8_UNORM, 1),
    SKYGLASS_FORMAT(R8_SNORM, 1),
    SKYGLASS_FORMAT(R8_UINT, 1),
    SKYGLASS_FORMAT(R8_SINT, 1),
    SKYGLASS_FORMAT(R8_SRGB, 1),
    SKYGLASS_FORMAT(R8G8_UNORM, 2),
    SKYGLASS_FORMAT(R8G8_SNORM, 2),
    SKYGLASS_FORMAT(R8G8_UINT, 2),
    SKYGLASS_FORMAT(R8G8_SINT, 2),
    SKYGLASS_FORMAT(R8G8B8_UNORM, 3),
    SKYGLASS_FORMAT(R8G8B8_SRGB, 3),
    SKYGLASS_FORMAT(R8G8B8A8_UNORM, 4),
    SKYGLASS_FORMAT(R8G8B8A8_SNORM, 4),
    SKYGLASS_FORMAT(R8G8B8A8_UINT, 4),
    SKYGLASS_FORMAT(R8G8B8A8_SINT, 4),
    SKYGLASS_FORMAT(R8G8B8A8_SRGB, 4),
    SKYGLASS_FORMAT(B8G8R8A8_UNORM, 4),
    SKYGLASS_FORMAT(B8G8R8A8_SRGB, 4),
    SKYGLASS_FORMAT(A2B10G10R10_UNORM_PACK32, 4),
    SKYGLASS_FORMAT(A2R10G10B10_UNORM_PACK32, 4),
    SKYGLASS_FORMAT(B10G11R11_UFLOAT_PACK32, 4),
    SKYGLASS_FORMAT(E5B9G9R9_UFLOAT_PACK32, 4),
    SKYGLASS_FORMAT(R16_UNORM, 2),
    SKYGLASS_FORMAT(R16_SNORM, 2),
    SKYGLASS_FORMAT(R16_UINT, 2),
    SKYGLASS_FORMAT(R16_SINT, 2),
    SKYGLASS_FORMAT(R16_SFLOAT, 2),
    SKYGLASS_FORMAT(R16G16_UNORM, 4),
    SKYGLASS_FORMAT(R16G16_SNORM, 4),
    SKYGLASS_FORMAT(R16G16_UINT, 4),
    SKYGLASS_FORMAT(R16G16_SINT, 4),
    SKYGLASS_FORMAT(R16G16_SFLOAT, 4),
    SKYGLASS_FORMAT(R16G16B16A16_UNORM, 8),
    SKYGLASS_FORMAT(R16G16B16A16_SNORM, 8),
    SKYGLASS_FORMAT(R16G16B16A16_UINT, 8),
    SKYGLASS_FORMAT(R16G16B16A16_SINT, 8),
    SKYGLASS_FORMAT(R16G16B16A16_SFLOAT, 8),
    SKYGLASS_FORMAT(R32_UINT, 4),
    SKYGLASS_FORMAT(R32_SINT, 4),
    SKYGLASS_FORMAT(R32_SFLOAT, 4),
    SKYGLASS_FORMAT(R32G32_UINT, 8),
    SKYGLASS_FORMAT(R32G32_SINT, 8),
    SKYGLASS_FORMAT(R32G32_SFLOAT, 8),
    SKYGLASS_FORMAT(R32G32B32_UINT, 12),
    SKYGLASS_FORMAT(R32G32B32_SINT, 12),
    SKYGLASS_FORMAT(R32G32B32_SFLOAT, 12),
    SKYGLASS_FORMAT(R32G32B32A32_UINT, 16),
    SKYGLASS_FORMAT(R32G32B32A32_SINT, 16),
    SKYGLASS_FORMAT(R32G32B32A32_SFLOAT, 16),
    SKYGLASS_FORMAT(R64_UINT, 8),
    SKYGLASS_FORMAT(R64_SINT, 8),
    SKYGLASS_FORMAT(R64_SFLOAT, 8),
    SKYGLASS_FORMAT(D16_UNORM, 2),
    SKYGLASS_FORMAT(X8_D24_UNORM_PACK32, 4),
    SKYGLASS_FORMAT(D32_SFLOAT, 4),
    SKYGLASS_FORMAT(S8_UINT, 1),
    SKYGLASS_FORMAT(D16_UNORM_S8_UINT, 3),
    SKYGLASS_FORMAT(D24_UNORM_S8_UINT, 4),
    SKYGLASS_FORMAT(D32_SFLOAT_S8_UINT, 5),
    // Block-compressed: named for messages, size 0 = "not a texel format".
    SKYGLASS_FORMAT(BC1_RGB_UNORM_BLOCK, 0),
    SKYGLASS_FORMAT(BC1_RGBA_UNORM_BLOCK, 0),
    SKYGLASS_FORMAT(BC3_UNORM_BLOCK, 0),
    SKYGLASS_FORMAT(BC5_UNORM_BLOCK, 0),
    SKYGLASS_FORMAT(BC6H_UFLOAT_BLOCK, 0),
    SKYGLASS_FORMAT(BC7_UNORM_BLOCK, 0),
    SKYGLASS_FORMAT(BC7_SRGB_BLOCK, 0),
    SKYGLASS_FORMAT(UNDEFINED, 0),
};
#undef SKYGLASS_FORMAT

const FormatFacts* find(VkFormat format) {
  for (const FormatFacts& f : k_formats)
    if (f.format == format) return &f;
  return nullptr;
}
}  // namespace

bool is_depth_format(VkFormat format) {
  switch (format) {
    case VK_FORMAT_D16_UNORM:
    case VK_FORMAT_X8_D24_UNORM_PACK32:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_D16_UNORM_S8_UINT:
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT: return true;
    default: return false;
  }
}

bool has_stencil(VkFormat format) {
  switch (format) {
    case VK_FORMAT_S8_UINT:
    case VK_FORMAT_D16_UNORM_S8_UINT:
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT: return true;
    default: return false;
  }
}

VkImageAspectFlags aspect_of(VkFormat format) {
  VkImageAspectFlags aspect = 0;
  if (is_depth_format(format)) aspect |= VK_IMAGE_ASPECT_DEPTH_BIT;
  if (has_stencil(format)) aspect |= VK_IMAGE_ASPECT_STENCIL_BIT;
  return aspect ? aspect : VkImageAspectFlags{VK_IMAGE_ASPECT_COLOR_BIT};
}

uint32_t format_texel_size(VkFormat format) {
  const FormatFacts* f = find(format);
  if (!f || f->size == 0)
    throw std::invalid_argument(std::string("no texel size for ") + to_string(format) +
                                ": only uncompressed formats are supported here");
  return f->size;
}

const char* to_string(VkFormat format) {
  if (const FormatFacts* f = find(format)) return f->name;
  thread_local std::string unknown;
  unknown = "VkFormat(" + std::to_string(static_cast<int>(format)) + ")";
  return unknown.c_str();
}

const char* usage_to_string(VkImageUsageFlags usage) {
  static constexpr struct {
    VkImageUsageFlagBits bit;
    const char* name;
  } k_bits[] = {
      {VK_IMAGE_USAGE_TRANSFER_SRC_BIT, "TRANSFER_SRC"},
      {VK_IMAGE_USAGE_TRANSFER_DST_BIT, "TRANSFER_DST"},
      {VK_IMAGE_USAGE_SAMPLED_BIT, "SAMPLED"},
      {VK_IMAGE_USAGE_STORAGE_BIT, "STORAGE"},
      {VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, "COLOR_ATTACHMENT"},
      {VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, "DEPTH_STENCIL_ATTACHMENT"},
      {VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT, "TRANSIENT_ATTACHMENT"},
      {VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT, "INPUT_ATTACHMENT"},
  };
  thread_local std::string text;
  text.clear();
  for (const auto& b : k_bits) {
    if (!(usage & b.bit)) continue;
    if (!text.empty()) text += '|';
    text += b.name;
  }
  if (text.empty()) text = "none";
  return text.c_str();
}

}  // namespace skyglass::core
