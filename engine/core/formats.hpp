#pragma once
// Facts about VkFormats that the core needs for copies and views (texel size, aspect).
// Only uncompressed formats are described; block-compressed ones are rejected by name.
#include <vulkan/vulkan_core.h>

#include <cstdint>

namespace skyglass::core {

bool is_depth_format(VkFormat format);          ///< has a depth aspect (D16, X8_D24, D32, ...S8)
bool has_stencil(VkFormat format);              ///< has a stencil aspect
VkImageAspectFlags aspect_of(VkFormat format);  ///< all aspects of the format
/// Bytes per texel. Throws std::invalid_argument for compressed or unknown formats.
uint32_t format_texel_size(VkFormat format);
/// "VK_FORMAT_R8G8B8A8_UNORM", or "VkFormat(<n>)" for formats this table lacks.
const char* to_string(VkFormat format);
/// "SAMPLED|STORAGE|TRANSFER_DST" for error messages.
const char* usage_to_string(VkImageUsageFlags usage);

}  // namespace skyglass::core
