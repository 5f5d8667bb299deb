// Format facts used by copies and views.
#include <gtest/gtest.h>

#include <stdexcept>

#include "engine/core/image.hpp"

using namespace skyglass::core;

TEST(Formats, TexelSizes) {
  EXPECT_EQ(format_texel_size(VK_FORMAT_R8G8B8A8_UNORM), 4u);
  EXPECT_EQ(format_texel_size(VK_FORMAT_R16G16B16A16_SFLOAT), 8u);
  EXPECT_EQ(format_texel_size(VK_FORMAT_R32G32B32A32_SFLOAT), 16u);
  EXPECT_EQ(format_texel_size(VK_FORMAT_R16G16_SFLOAT), 4u);
  EXPECT_EQ(format_texel_size(VK_FORMAT_D32_SFLOAT), 4u);
  EXPECT_THROW(format_texel_size(VK_FORMAT_BC7_UNORM_BLOCK), std::invalid_argument);
  EXPECT_THROW(format_texel_size(VK_FORMAT_UNDEFINED), std::invalid_argument);
}

TEST(Formats, DepthAndAspects) {
  EXPECT_TRUE(is_depth_format(VK_FORMAT_D32_SFLOAT));
  EXPECT_TRUE(is_depth_format(VK_FORMAT_D24_UNORM_S8_UINT));
  EXPECT_FALSE(is_depth_format(VK_FORMAT_R32_SFLOAT));
  EXPECT_FALSE(is_depth_format(VK_FORMAT_S8_UINT));
  EXPECT_EQ(aspect_of(VK_FORMAT_R8G8B8A8_UNORM), VK_IMAGE_ASPECT_COLOR_BIT);
  EXPECT_EQ(aspect_of(VK_FORMAT_D32_SFLOAT), VK_IMAGE_ASPECT_DEPTH_BIT);
  EXPECT_EQ(aspect_of(VK_FORMAT_D32_SFLOAT_S8_UINT),
            VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT);
  EXPECT_EQ(aspect_of(VK_FORMAT_S8_UINT), VK_IMAGE_ASPECT_STENCIL_BIT);
}

TEST(Formats, NamesAndMipCounts) {
  EXPECT_STREQ(to_string(VK_FORMAT_R16G16B16A16_SFLOAT), "VK_FORMAT_R16G16B16A16_SFLOAT");
  EXPECT_STREQ(usage_to_string(VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT),
               "SAMPLED|STORAGE");
  EXPECT_EQ(full_mip_count(1, 1), 1u);
  EXPECT_EQ(full_mip_count(37, 19), 6u);  // 37,18,9,4,2,1
  EXPECT_EQ(full_mip_count(256, 64, 32), 9u);
}
