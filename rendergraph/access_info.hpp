#pragma once
// The one table that turns a declared Access into synchronization2 terms: the
// pipeline stages and access mask it happens in, the image layout it needs and the
// usage flag the resource must be created with. Barriers, usage flags and error
// messages all come from here, so the mapping lives in exactly one place.
#include "rendergraph/graph.hpp"
#include "rendergraph/types.hpp"

#include <cstdint>

namespace skyglass::rg {

/// What one access needs from the resource it touches.
struct AccessInfo {
  VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_NONE;
  VkAccessFlags2 access = VK_ACCESS_2_NONE;
  VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;  ///< UNDEFINED for buffer accesses
  VkImageUsageFlags image_usage = 0;
  VkBufferUsageFlags buffer_usage = 0;
};

/// Every access bit that writes memory: only these need an availability operation,
/// so only these appear in a barrier's src access mask.
inline constexpr VkAccessFlags2 k_write_access_mask =
    VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
    VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_HOST_WRITE_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;

/// Accesses that happen in a shader and therefore take Stage bits.
bool is_shader_access(Access a);
/// Accesses valid on an image / on a buffer (transfer accesses are valid on both).
bool is_image_access(Access a);
bool is_buffer_access(Access a);

bool is_depth_format(VkFormat f);    ///< has a depth aspect (D16, X8D24, D32, D16S8, D24S8, D32S8)
bool has_stencil(VkFormat f);        ///< has a stencil aspect

/// Shader stage bits of `stages`; Stage::None defaults by pass type
/// (Graphics → fragment, Compute → compute, Transfer → none: an error at declaration).
VkPipelineStageFlags2 shader_stage_flags(Stage stages, PassType type);

/// The stages, access mask, layout and usage of `access` on a resource of `format`
/// (VK_FORMAT_UNDEFINED for buffers). Depth formats get depth layouts:
///   sampled / depth read → DEPTH_READ_ONLY_OPTIMAL (DEPTH_STENCIL_READ_ONLY_OPTIMAL with stencil),
///   depth write          → DEPTH_ATTACHMENT_OPTIMAL (DEPTH_STENCIL_ATTACHMENT_OPTIMAL with stencil).
AccessInfo access_info(Access access, Stage stages, PassType type, VkFormat format);

/// Bytes per texel of common formats; 0 for a format not in the table.
uint32_t format_size(VkFormat f);
/// Bytes an image takes: texel size × w × h × d × layers, summed over the mip chain
/// (about ×4/3 for a full 2D chain). Formats not in the table count 16 bytes per texel.
uint64_t estimate_bytes(const ImageDesc& desc);

/// "COLOR_ATTACHMENT_OPTIMAL" etc., for messages and dumps.
const char* layout_name(VkImageLayout layout);

}  // namespace skyglass::rg
