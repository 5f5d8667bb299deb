// Access → synchronization2 mapping. Why a table rather than per-pass barriers:
// a pass states *what* it does (sampled, color attachment, ...) and the graph
// derives *how* to synchronize it, so no pass ever writes a barrier by hand.
#include "rendergraph/access_info.hpp"

#include <algorithm>

namespace skyglass::rg {

bool is_shader_access(Access a) {
  switch (a) {
    case Access::Sampled:
    case Access::StorageImageRead:
    case Access::StorageImageWrite:
    case Access::StorageImageReadWrite:
    case Access::UniformBuffer:
    case Access::StorageBufferRead:
    case Access::StorageBufferWrite:
      return true;
    default:
      return false;
  }
}

bool is_image_access(Access a) {
  switch (a) {
    case Access::Sampled:
    case Access::StorageImageRead:
    case Access::StorageImageWrite:
    case Access::StorageImageReadWrite:
    case Access::ColorAttachmentWrite:
    case Access::ColorAttachmentBlend:
    case Access::DepthAttachmentWrite:
    case Access::DepthAttachmentRead:
    case Access::TransferSrc:
    case Access::TransferDst:
      return true;
    default:
      return false;
  }
}

bool is_buffer_access(Access a) {
  switch (a) {
    case Access::TransferSrc:
    case Access::TransferDst:
    case Access::UniformBuffer:
    case Access::StorageBufferRead:
    case Access::StorageBufferWrite:
    case Access::VertexBuffer:
    case Access::IndexBuffer:
    case Access::IndirectBuffer:
    case Access::HostRead:
    case Access::ConditionalRenderingRead:
      return true;
    default:
      return false;
  }
}

bool is_depth_format(VkFormat f) {
  switch (f) {
    case VK_FORMAT_D16_UNORM:
    case VK_FORMAT_X8_D24_UNORM_PACK32:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_D16_UNORM_S8_UINT:
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT:
      return true;
    default:
      return false;
  }
}

bool has_stencil(VkFormat f) {
  return f == VK_FORMAT_D16_UNORM_S8_UINT || f == VK_FORMAT_D24_UNORM_S8_UINT ||
         f == VK_FORMAT_D32_SFLOAT_S8_UINT || f == VK_FORMAT_S8_UINT;
}

VkPipelineStageFlags2 shader_stage_flags(Stage stages, PassType type) {
  if (stages == Stage::None) {
    switch (type) {
      case PassType::Graphics: return VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
      case PassType::Compute: return VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
      case PassType::Transfer: return VK_PIPELINE_STAGE_2_NONE;
    }
  }
  VkPipelineStageFlags2 flags = VK_PIPELINE_STAGE_2_NONE;
  if (has_stage(stages, Stage::Vertex)) flags |= VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT;
  if (has_stage(stages, Stage::Fragment)) flags |= VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
  if (has_stage(stages, Stage::Compute)) flags |= VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
  return flags;
}

AccessInfo access_info(Access access, Stage stages, PassType type, VkFormat format) {
  const VkPipelineStageFlags2 shader = shader_stage_flags(stages, type);
  const bool depth = is_depth_format(format);
  const bool stencil = has_stencil(format);
  // Depth images are read through the depth read-only layouts so that a pass may
  // sample depth and depth-test against it at once with one layout.
  const VkImageLayout read_only = !depth   ? VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL
                                  : stencil ? VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL
                                            : VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL;
  constexpr VkPipelineStageFlags2 fragment_tests =
      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
  switch (access) {
    case Access::Sampled:
      return {shader, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, read_only, VK_IMAGE_USAGE_SAMPLED_BIT, 0};
    case Access::StorageImageRead:
      return {shader, VK_ACCESS_2_SHADER_STORAGE_READ_BIT, VK_IMAGE_LAYOUT_GENERAL,
              VK_IMAGE_USAGE_STORAGE_BIT, 0};
    case Access::StorageImageWrite:
      return {shader, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL,
              VK_IMAGE_USAGE_STORAGE_BIT, 0};
    case Access::StorageImageReadWrite:
      return {shader, VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
              VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_USAGE_STORAGE_BIT, 0};
    case Access::ColorAttachmentWrite:
      return {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
              VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, 0};
    case Access::ColorAttachmentBlend:
      return {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
              VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
              VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, 0};
    case Access::DepthAttachmentWrite:
      return {fragment_tests,
              VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                  VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
              stencil ? VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL
                      : VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
              VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, 0};
    case Access::DepthAttachmentRead:
      return {fragment_tests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT, read_only,
              VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, 0};
    case Access::TransferSrc:
      return {VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
              VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
              VK_BUFFER_USAGE_TRANSFER_SRC_BIT};
    case Access::TransferDst:
      return {VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
              VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_USAGE_TRANSFER_DST_BIT,
              VK_BUFFER_USAGE_TRANSFER_DST_BIT};
    case Access::UniformBuffer:
      return {shader, VK_ACCESS_2_UNIFORM_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED, 0,
              VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT};
    case Access::StorageBufferRead:
      return {shader, VK_ACCESS_2_SHADER_STORAGE_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED, 0,
              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT};
    case Access::StorageBufferWrite:
      return {shader, VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
              VK_IMAGE_LAYOUT_UNDEFINED, 0, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT};
    case Access::VertexBuffer:
      return {VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT,
              VK_IMAGE_LAYOUT_UNDEFINED, 0, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT};
    case Access::IndexBuffer:
      return {VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT, VK_ACCESS_2_INDEX_READ_BIT,
              VK_IMAGE_LAYOUT_UNDEFINED, 0, VK_BUFFER_USAGE_INDEX_BUFFER_BIT};
    case Access::IndirectBuffer:
      return {VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT,
              VK_IMAGE_LAYOUT_UNDEFINED, 0, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT};
    case Access::HostRead:
      return {VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED, 0,
              0};
    case Access::ConditionalRenderingRead:
      return {VK_PIPELINE_STAGE_2_CONDITIONAL_RENDERING_BIT_EXT, VK_ACCESS_2_CONDITIONAL_RENDERING_READ_BIT_EXT,
              VK_IMAGE_LAYOUT_UNDEFINED, 0, VK_BUFFER_USAGE_CONDITIONAL_RENDERING_BIT_EXT};
  }
  return {};
}

uint32_t format_size(VkFormat f) {
  switch (f) {
    case VK_FORMAT_R8_UNORM:
    case VK_FORMAT_R8_SRGB:
    case VK_FORMAT_R8_UINT:
    case VK_FORMAT_S8_UINT:
      return 1;
    case VK_FORMAT_R8G8_UNORM:
    case VK_FORMAT_R8G8_SRGB:
    case VK_FORMAT_R16_SFLOAT:
    case VK_FORMAT_R16_UNORM:
    case VK_FORMAT_R16_UINT:
    case VK_FORMAT_D16_UNORM:
      return 2;
    case VK_FORMAT_D16_UNORM_S8_UINT:
      return 3;
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB:
    case VK_FORMAT_R16G16_SFLOAT:
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_R32_UINT:
    case VK_FORMAT_B10G11R11_UFLOAT_PACK32:
    case VK_FORMAT_A2B10G10R10_UNORM_PACK32:
    case VK_FORMAT_X8_D24_UNORM_PACK32:
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT:
      return 4;
    case VK_FORMAT_D32_SFLOAT_S8_UINT:  // 4 + 1, padded to 8 by every implementation we know
    case VK_FORMAT_R16G16B16A16_SFLOAT:
    case VK_FORMAT_R32G32_SFLOAT:
    case VK_FORMAT_R32G32_UINT:
      return 8;
    case VK_FORMAT_R32G32B32A32_SFLOAT:
    case VK_FORMAT_R32G32B32A32_UINT:
      return 16;
    default:
      return 0;
  }
}

uint64_t estimate_bytes(const ImageDesc& desc) {
  const uint32_t known = format_size(desc.format);
  const uint64_t texel = known != 0 ? known : 16;
  uint64_t total = 0;
  uint64_t w = std::max(desc.width, 1u), h = std::max(desc.height, 1u), d = std::max(desc.depth, 1u);
  for (uint32_t mip = 0; mip < std::max(desc.mip_levels, 1u); ++mip) {
    total += w * h * d;
    w = std::max<uint64_t>(w / 2, 1);
    h = std::max<uint64_t>(h / 2, 1);
    d = std::max<uint64_t>(d / 2, 1);
  }
  return total * texel * std::max(desc.array_layers, 1u);
}

const char* layout_name(VkImageLayout layout) {
  switch (layout) {
    case VK_IMAGE_LAYOUT_UNDEFINED: return "UNDEFINED";
    case VK_IMAGE_LAYOUT_GENERAL: return "GENERAL";
    case VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL: return "COLOR_ATTACHMENT_OPTIMAL";
    case VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL: return "DEPTH_STENCIL_ATTACHMENT_OPTIMAL";
    case VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL: return "DEPTH_STENCIL_READ_ONLY_OPTIMAL";
    case VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL: return "SHADER_READ_ONLY_OPTIMAL";
    case VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL: return "TRANSFER_SRC_OPTIMAL";
    case VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL: return "TRANSFER_DST_OPTIMAL";
    case VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL: return "DEPTH_ATTACHMENT_OPTIMAL";
    case VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL: return "DEPTH_READ_ONLY_OPTIMAL";
    case VK_IMAGE_LAYOUT_PRESENT_SRC_KHR: return "PRESENT_SRC_KHR";
    default: return "(other layout)";
  }
}

}  // namespace skyglass::rg
