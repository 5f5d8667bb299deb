// The Access → synchronization2 table, entry by entry, and the format sizes that
// alias-group estimates rest on.
#include "rendergraph/access_info.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace skyglass::rg {
namespace {

constexpr VkFormat kColor = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkPipelineStageFlags2 kTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;

TEST(RgAccessInfo, SampledDefaultsToFragmentInGraphicsAndComputeInCompute) {
  const AccessInfo g = access_info(Access::Sampled, Stage::None, PassType::Graphics, kColor);
  EXPECT_EQ(g.stages, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);
  EXPECT_EQ(g.access, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
  EXPECT_EQ(g.layout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  EXPECT_EQ(g.image_usage, static_cast<VkImageUsageFlags>(VK_IMAGE_USAGE_SAMPLED_BIT));
  const AccessInfo c = access_info(Access::Sampled, Stage::None, PassType::Compute, kColor);
  EXPECT_EQ(c.stages, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
  const AccessInfo vf =
      access_info(Access::Sampled, Stage::Vertex | Stage::Fragment, PassType::Compute, kColor);
  EXPECT_EQ(vf.stages, VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);
}

TEST(RgAccessInfo, ImageAccessTable) {
  struct Row {
    Access access;
    VkPipelineStageFlags2 stages;
    VkAccessFlags2 mask;
    VkImageLayout layout;
    VkImageUsageFlags usage;
  };
  const Row rows[] = {
      {Access::StorageImageRead, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
       VK_ACCESS_2_SHADER_STORAGE_READ_BIT, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_USAGE_STORAGE_BIT},
      {Access::StorageImageWrite, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
       VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_USAGE_STORAGE_BIT},
      {Access::StorageImageReadWrite, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
       VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
       VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_USAGE_STORAGE_BIT},
      {Access::ColorAttachmentWrite, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
       VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
       VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT},
      {Access::ColorAttachmentBlend, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
       VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
       VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT},
      {Access::TransferSrc, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
       VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_USAGE_TRANSFER_SRC_BIT},
      {Access::TransferDst, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_USAGE_TRANSFER_DST_BIT},
  };
  for (const Row& row : rows) {
    const AccessInfo i = access_info(row.access, Stage::None, PassType::Compute, kColor);
    EXPECT_EQ(i.stages, row.stages) << to_string(row.access);
    EXPECT_EQ(i.access, row.mask) << to_string(row.access);
    EXPECT_EQ(i.layout, row.layout) << to_string(row.access);
    EXPECT_EQ(i.image_usage, row.usage) << to_string(row.access);
  }
}

TEST(RgAccessInfo, DepthFormatsGetDepthLayouts) {
  const AccessInfo w = access_info(Access::DepthAttachmentWrite, Stage::None, PassType::Graphics,
                                   VK_FORMAT_D32_SFLOAT);
  EXPECT_EQ(w.stages, kTests);
  EXPECT_EQ(w.access, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                          VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
  EXPECT_EQ(w.layout, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  EXPECT_EQ(w.image_usage, static_cast<VkImageUsageFlags>(VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT));
  const AccessInfo r = access_info(Access::DepthAttachmentRead, Stage::None, PassType::Graphics,
                                   VK_FORMAT_D16_UNORM);
  EXPECT_EQ(r.stages, kTests);
  EXPECT_EQ(r.access, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);
  EXPECT_EQ(r.layout, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
  EXPECT_EQ(access_info(Access::Sampled, Stage::None, PassType::Graphics, VK_FORMAT_X8_D24_UNORM_PACK32).layout,
            VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL);
  // With a stencil aspect the combined depth-stencil layouts are used.
  EXPECT_EQ(access_info(Access::DepthAttachmentWrite, Stage::None, PassType::Graphics,
                        VK_FORMAT_D24_UNORM_S8_UINT).layout,
            VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
  EXPECT_EQ(access_info(Access::Sampled, Stage::None, PassType::Graphics, VK_FORMAT_D32_SFLOAT_S8_UINT).layout,
            VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
  EXPECT_EQ(access_info(Access::DepthAttachmentRead, Stage::None, PassType::Graphics,
                        VK_FORMAT_D32_SFLOAT_S8_UINT).layout,
            VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
}

TEST(RgAccessInfo, BufferAccessTable) {
  struct Row {
    Access access;
    VkPipelineStageFlags2 stages;
    VkAccessFlags2 mask;
    VkBufferUsageFlags usage;
  };
  const Row rows[] = {
      {Access::UniformBuffer, VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, VK_ACCESS_2_UNIFORM_READ_BIT,
       VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT},
      {Access::StorageBufferRead, VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT,
       VK_ACCESS_2_SHADER_STORAGE_READ_BIT, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT},
      {Access::StorageBufferWrite, VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT,
       VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT},
      {Access::VertexBuffer, VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT,
       VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT},
      {Access::IndexBuffer, VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT, VK_ACCESS_2_INDEX_READ_BIT,
       VK_BUFFER_USAGE_INDEX_BUFFER_BIT},
      {Access::IndirectBuffer, VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT,
       VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT},
      {Access::TransferSrc, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
       VK_BUFFER_USAGE_TRANSFER_SRC_BIT},
      {Access::TransferDst, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
       VK_BUFFER_USAGE_TRANSFER_DST_BIT},
      {Access::HostRead, VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT, 0},
  };
  for (const Row& row : rows) {
    const AccessInfo i =
        access_info(row.access, Stage::Vertex, PassType::Graphics, VK_FORMAT_UNDEFINED);
    EXPECT_EQ(i.stages, row.stages) << to_string(row.access);
    EXPECT_EQ(i.access, row.mask) << to_string(row.access);
    EXPECT_EQ(i.buffer_usage, row.usage) << to_string(row.access);
  }
}

TEST(RgAccessInfo, WriteAccessesAreExactlyThoseWithWriteBits) {
  for (int a = 0; a <= static_cast<int>(Access::HostRead); ++a) {
    const Access access = static_cast<Access>(a);
    const AccessInfo i = access_info(access, Stage::Compute, PassType::Compute, kColor);
    EXPECT_EQ(is_write(access), (i.access & k_write_access_mask) != 0) << to_string(access);
    EXPECT_NE(i.stages, VK_PIPELINE_STAGE_2_NONE) << to_string(access);
    EXPECT_TRUE(is_image_access(access) || is_buffer_access(access)) << to_string(access);
  }
}

TEST(RgAccessInfo, EnumNamesAreDistinct) {
  std::set<std::string> names;
  for (int a = 0; a <= static_cast<int>(Access::HostRead); ++a)
    names.insert(to_string(static_cast<Access>(a)));
  EXPECT_EQ(names.size(), static_cast<size_t>(Access::HostRead) + 1);
  EXPECT_STREQ(to_string(Access::Sampled), "sampled");
  EXPECT_STREQ(to_string(Lifetime::Transient), "transient");
  EXPECT_STREQ(to_string(Lifetime::Persistent), "persistent");
  EXPECT_STREQ(to_string(Lifetime::Imported), "imported");
  EXPECT_STREQ(to_string(CompileErrorKind::StaleHandle), "stale handle");
  EXPECT_STREQ(to_string(CompileErrorKind::Cycle), "cycle");
}

TEST(RgAccessInfo, FormatSizes) {
  EXPECT_EQ(format_size(VK_FORMAT_R8_UNORM), 1u);
  EXPECT_EQ(format_size(VK_FORMAT_R8G8_UNORM), 2u);
  EXPECT_EQ(format_size(VK_FORMAT_R8G8B8A8_UNORM), 4u);
  EXPECT_EQ(format_size(VK_FORMAT_R8G8B8A8_SRGB), 4u);
  EXPECT_EQ(format_size(VK_FORMAT_R16_SFLOAT), 2u);
  EXPECT_EQ(format_size(VK_FORMAT_R16G16_SFLOAT), 4u);
  EXPECT_EQ(format_size(VK_FORMAT_R16G16B16A16_SFLOAT), 8u);
  EXPECT_EQ(format_size(VK_FORMAT_R32_SFLOAT), 4u);
  EXPECT_EQ(format_size(VK_FORMAT_R32G32_SFLOAT), 8u);
  EXPECT_EQ(format_size(VK_FORMAT_R32G32B32A32_SFLOAT), 16u);
  EXPECT_EQ(format_size(VK_FORMAT_R32_UINT), 4u);
  EXPECT_EQ(format_size(VK_FORMAT_R32G32_UINT), 8u);
  EXPECT_EQ(format_size(VK_FORMAT_R32G32B32A32_UINT), 16u);
  EXPECT_EQ(format_size(VK_FORMAT_B10G11R11_UFLOAT_PACK32), 4u);
  EXPECT_EQ(format_size(VK_FORMAT_A2B10G10R10_UNORM_PACK32), 4u);
  EXPECT_EQ(format_size(VK_FORMAT_D16_UNORM), 2u);
  EXPECT_EQ(format_size(VK_FORMAT_D32_SFLOAT), 4u);
  EXPECT_EQ(format_size(VK_FORMAT_D24_UNORM_S8_UINT), 4u);
  EXPECT_EQ(format_size(VK_FORMAT_D32_SFLOAT_S8_UINT), 8u);
  EXPECT_EQ(format_size(VK_FORMAT_BC7_UNORM_BLOCK), 0u);  // not in the table
}

TEST(RgAccessInfo, EstimateBytesCountsTexelsLayersAndMips) {
  ImageDesc lut{256, 64, 1, 1, 1, VK_FORMAT_R32G32B32A32_SFLOAT};
  EXPECT_EQ(estimate_bytes(lut), 256u * 64u * 16u);
  ImageDesc volume{256, 128, 32, 1, 1, VK_FORMAT_R16G16B16A16_SFLOAT};
  EXPECT_EQ(estimate_bytes(volume), 256u * 128u * 32u * 8u);
  ImageDesc mips{4, 4, 1, 3, 2, VK_FORMAT_R8G8B8A8_UNORM};
  EXPECT_EQ(estimate_bytes(mips), (16u + 4u + 1u) * 4u * 2u);
  // A full 2D chain is close to 4/3 of the top level.
  ImageDesc chain{1024, 1024, 1, 11, 1, VK_FORMAT_R8_UNORM};
  EXPECT_NEAR(static_cast<double>(estimate_bytes(chain)), 1024.0 * 1024.0 * 4.0 / 3.0, 16.0);
}

}  // namespace
}  // namespace skyglass::rg
