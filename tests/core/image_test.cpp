// Images and image transfers: texel-exact round trips (RGBA8, RGBA32F, odd sizes,
// array layers), generated mips checked against a box filter, and clear errors.
#include "engine/core/image.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <stdexcept>
#include <vector>

#include "engine/core/transfer.hpp"
#include "tests/support/vulkan_test.hpp"

using namespace skyglass;
using namespace skyglass::core;

namespace {

class ImageTest : public test::VulkanTest {};

constexpr VkImageUsageFlags k_rw =
    VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
constexpr VkImageLayout k_read = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;

std::vector<std::byte> random_bytes(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<std::byte> bytes(n);
  for (std::byte& b : bytes) b = static_cast<std::byte>(rng() & 0xff);
  return bytes;
}

std::vector<float> random_floats(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> dist(-100.0f, 100.0f);
  std::vector<float> v(n);
  for (float& f : v) f = dist(rng);
  return v;
}

template <typename T>
std::span<const std::byte> bytes_of(const std::vector<T>& v) {
  return std::as_bytes(std::span(v));
}

template <typename T>
std::vector<T> as_vector(const std::vector<std::byte>& bytes) {
  std::vector<T> v(bytes.size() / sizeof(T));
  std::memcpy(v.data(), bytes.data(), v.size() * sizeof(T));
  return v;
}

}  // namespace

TEST_F(ImageTest, Rgba8RoundTripIsExact) {
  for (auto [w, h] : {std::pair{64u, 64u}, std::pair{37u, 19u}, std::pair{1u, 1u}}) {
    Image image(ctx(), {.width = w,
                        .height = h,
                        .format = VK_FORMAT_R8G8B8A8_UNORM,
                        .usage = k_rw,
                        .name = "rgba8"});
    const auto data = random_bytes(size_t{w} * h * 4, w);
    upload_image(ctx(), image, data, k_read, false);
    EXPECT_EQ(read_image(ctx(), image, k_read), data) << w << "x" << h;
  }
}

TEST_F(ImageTest, Rgba32fOddSizeRoundTripIsExact) {
  Image image(ctx(), {.width = 37,
                      .height = 19,
                      .format = VK_FORMAT_R32G32B32A32_SFLOAT,
                      .usage = k_rw,
                      .name = "rgba32f"});
  const auto data = random_floats(37 * 19 * 4, 5);
  upload_image(ctx(), image, bytes_of(data), VK_IMAGE_LAYOUT_GENERAL, false);
  EXPECT_EQ(as_vector<float>(read_image(ctx(), image, VK_IMAGE_LAYOUT_GENERAL)), data);
  // Reading twice works: read_image restored the layout it was given.
  EXPECT_EQ(as_vector<float>(read_image(ctx(), image, VK_IMAGE_LAYOUT_GENERAL)), data);
  // Re-uploading over written contents is ordered after them (sync validation checks it).
  const auto second = random_floats(37 * 19 * 4, 55);
  upload_image(ctx(), image, bytes_of(second), VK_IMAGE_LAYOUT_GENERAL, false);
  EXPECT_EQ(as_vector<float>(read_image(ctx(), image, VK_IMAGE_LAYOUT_GENERAL)), second);
}

TEST_F(ImageTest, ArrayLayersAreReadSeparately) {
  Image image(ctx(), {.width = 8,
                      .height = 4,
                      .array_layers = 3,
                      .format = VK_FORMAT_R8G8B8A8_UNORM,
                      .usage = k_rw,
                      .name = "array"});
  const size_t layer_bytes = 8 * 4 * 4;
  const auto data = random_bytes(layer_bytes * 3, 6);
  upload_image(ctx(), image, data, k_read, false);
  for (uint32_t layer = 0; layer < 3; ++layer) {
    const auto back = read_image(ctx(), image, k_read, 0, layer);
    ASSERT_EQ(back.size(), layer_bytes);
    EXPECT_TRUE(std::equal(back.begin(), back.end(), data.begin() + long(layer * layer_bytes)))
        << "layer " << layer;
  }
  EXPECT_NE(image.view(), VK_NULL_HANDLE);
}

TEST_F(ImageTest, GeneratedMipsAreBoxFilteredLevels) {
  // Even sizes: a 2:1 linear blit samples exactly between four texels, i.e. their mean.
  constexpr uint32_t size = 16;
  Image image(ctx(), {.width = size,
                      .height = size,
                      .mip_levels = full_mip_count(size, size),
                      .format = VK_FORMAT_R32G32B32A32_SFLOAT,
                      .usage = k_rw,
                      .name = "mipped"});
  ASSERT_EQ(image.mip_levels(), 5u);
  const auto level0 = random_floats(size * size * 4, 7);
  upload_image(ctx(), image, bytes_of(level0), k_read, true);

  std::vector<float> expected = level0;
  for (uint32_t mip = 1; mip < image.mip_levels(); ++mip) {
    const uint32_t w = size >> mip, pw = w * 2;
    std::vector<float> next(size_t{w} * w * 4);
    for (uint32_t y = 0; y < w; ++y)
      for (uint32_t x = 0; x < w; ++x)
        for (uint32_t c = 0; c < 4; ++c) {
          auto at = [&](uint32_t xx, uint32_t yy) { return expected[(yy * pw + xx) * 4 + c]; };
          next[(y * w + x) * 4 + c] = 0.25f * (at(2 * x, 2 * y) + at(2 * x + 1, 2 * y) +
                                               at(2 * x, 2 * y + 1) + at(2 * x + 1, 2 * y + 1));
        }
    expected = next;
    const auto got = as_vector<float>(read_image(ctx(), image, k_read, mip));
    ASSERT_EQ(got.size(), expected.size()) << "mip " << mip;
    // Metric: max absolute error; values are in [-100, 100], so 1e-3 is ~1e-5 relative.
    float max_error = 0.0f;
    for (size_t i = 0; i < got.size(); ++i)
      max_error = std::max(max_error, std::abs(got[i] - expected[i]));
    EXPECT_LT(max_error, 1e-3f) << "mip " << mip;
  }
  // mip 0 untouched by the blits
  EXPECT_EQ(as_vector<float>(read_image(ctx(), image, k_read, 0)), level0);
}

TEST_F(ImageTest, GeneratedMipsOfAnOddSizeKeepAConstantColour) {
  Image image(ctx(), {.width = 37,
                      .height = 19,
                      .mip_levels = full_mip_count(37, 19),
                      .format = VK_FORMAT_R8G8B8A8_UNORM,
                      .usage = k_rw,
                      .name = "odd.mips"});
  std::vector<uint8_t> level0(37 * 19 * 4);
  for (size_t i = 0; i < level0.size(); i += 4) {
    level0[i] = 10;
    level0[i + 1] = 128;
    level0[i + 2] = 250;
    level0[i + 3] = 255;
  }
  upload_image(ctx(), image, bytes_of(level0), k_read, true);
  for (uint32_t mip = 0; mip < image.mip_levels(); ++mip) {
    const VkExtent3D e = image.extent(mip);
    const auto got = as_vector<uint8_t>(read_image(ctx(), image, k_read, mip));
    ASSERT_EQ(got.size(), size_t{e.width} * e.height * 4) << "mip " << mip;
    for (size_t i = 0; i < got.size(); ++i)
      ASSERT_NEAR(got[i], level0[i % 4], 1) << "mip " << mip << " byte " << i;
  }
  EXPECT_EQ(image.extent(5).width, 1u);
  EXPECT_EQ(image.extent(5).height, 1u);
}

TEST_F(ImageTest, BadExtentsNameTheImage) {
  try {
    Image image(ctx(), {.width = 0,
                        .height = 16,
                        .format = VK_FORMAT_R8G8B8A8_UNORM,
                        .usage = VK_IMAGE_USAGE_SAMPLED_BIT,
                        .name = "gbuffer.albedo"});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("gbuffer.albedo"), std::string::npos) << what;
    EXPECT_NE(what.find("width"), std::string::npos) << what;
  }
  const uint32_t too_big = ctx().limits().maxImageDimension2D + 1;
  try {
    Image image(ctx(), {.width = too_big,
                        .height = 4,
                        .format = VK_FORMAT_R8G8B8A8_UNORM,
                        .usage = VK_IMAGE_USAGE_SAMPLED_BIT,
                        .name = "huge"});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("huge"), std::string::npos) << what;
    EXPECT_NE(what.find(std::to_string(too_big - 1)), std::string::npos) << what;  // the limit
  }
  EXPECT_THROW(Image(ctx(), {.width = 4,
                             .height = 4,
                             .mip_levels = 4,
                             .format = VK_FORMAT_R8G8B8A8_UNORM,
                             .usage = VK_IMAGE_USAGE_SAMPLED_BIT,
                             .name = "too.many.mips"}),
               std::invalid_argument);
  EXPECT_THROW(
      Image(ctx(),
            {.width = 4, .height = 4, .usage = VK_IMAGE_USAGE_SAMPLED_BIT, .name = "no.format"}),
      std::invalid_argument);
}

TEST_F(ImageTest, UnsupportedFormatUsageNamesImageFormatAndUsage) {
  // No driver renders into a block-compressed format.
  try {
    Image image(ctx(), {.width = 64,
                        .height = 64,
                        .format = VK_FORMAT_BC7_UNORM_BLOCK,
                        .usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                        .name = "lut.bc7"});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("lut.bc7"), std::string::npos) << what;
    EXPECT_NE(what.find("VK_FORMAT_BC7_UNORM_BLOCK"), std::string::npos) << what;
    EXPECT_NE(what.find("COLOR_ATTACHMENT"), std::string::npos) << what;
  }
}

TEST_F(ImageTest, UploadRejectsWrongSizes) {
  Image image(ctx(), {.width = 4,
                      .height = 4,
                      .format = VK_FORMAT_R8G8B8A8_UNORM,
                      .usage = k_rw,
                      .name = "sized"});
  const auto data = random_bytes(4 * 4 * 4 - 1, 8);
  EXPECT_THROW(upload_image(ctx(), image, data, k_read, false), std::invalid_argument);
  const auto ok = random_bytes(4 * 4 * 4, 8);
  upload_image(ctx(), image, ok, k_read, false);
  EXPECT_THROW(read_image(ctx(), image, k_read, 1), std::out_of_range);
  EXPECT_THROW(read_image(ctx(), image, VK_IMAGE_LAYOUT_UNDEFINED), std::invalid_argument);
}

TEST_F(ImageTest, AliasedImagesShareCallerMemory) {
  const ImageCreateInfo info{.width = 32,
                             .height = 32,
                             .format = VK_FORMAT_R16G16B16A16_SFLOAT,
                             .usage = k_rw,
                             .name = "alias.a"};
  const VkMemoryRequirements req = Image::requirements(ctx(), info);
  EXPECT_GE(req.size, VkDeviceSize{32 * 32 * 8});
  const Allocation memory = ctx().memory().allocate(req, MemoryUsage::DeviceLocal, false, "pool");
  const auto stats = ctx().memory().stats();
  {
    Image a = Image::create_aliased(ctx(), info, memory.memory, memory.offset);
    ImageCreateInfo info_b = info;
    info_b.name = "alias.b";
    Image b = Image::create_aliased(ctx(), info_b, memory.memory, memory.offset);
    EXPECT_FALSE(a.allocation().valid());
    EXPECT_NE(a.view(), VK_NULL_HANDLE);
    EXPECT_EQ(ctx().memory().stats().allocation_count, stats.allocation_count);  // no new memory
    const auto data = random_bytes(32 * 32 * 8, 9);
    upload_image(ctx(), a, data, k_read, false);
    EXPECT_EQ(read_image(ctx(), a, k_read), data);
    if (req.alignment > 1) {
      EXPECT_THROW(Image::create_aliased(ctx(), info, memory.memory, memory.offset + 1),
                   std::invalid_argument);
    }
  }
  ctx().memory().free(memory);
}

TEST_F(ImageTest, ViewTypesFollowDepthAndLayers) {
  Image volume(ctx(), {.width = 8,
                       .height = 8,
                       .depth = 4,
                       .format = VK_FORMAT_R16G16B16A16_SFLOAT,
                       .usage = k_rw | VK_IMAGE_USAGE_STORAGE_BIT,
                       .name = "volume"});
  EXPECT_NE(volume.view(), VK_NULL_HANDLE);
  const auto data = random_bytes(8 * 8 * 4 * 8, 10);
  upload_image(ctx(), volume, data, VK_IMAGE_LAYOUT_GENERAL, false);
  EXPECT_EQ(read_image(ctx(), volume, VK_IMAGE_LAYOUT_GENERAL), data);  // all slices
  Image transfer_only(ctx(), {.width = 4,
                              .height = 4,
                              .format = VK_FORMAT_R8G8B8A8_UNORM,
                              .usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                              .name = "copy.target"});
  EXPECT_EQ(transfer_only.view(), VK_NULL_HANDLE);  // no view usage, no view
  Image depth(ctx(),
              {.width = 16,
               .height = 16,
               .format = VK_FORMAT_D32_SFLOAT,
               .usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                        VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
               .name = "depth"});
  EXPECT_EQ(depth.aspect(), VK_IMAGE_ASPECT_DEPTH_BIT);
  std::vector<float> z(16 * 16);
  for (size_t i = 0; i < z.size(); ++i) z[i] = static_cast<float>(i) / 256.0f;
  upload_image(ctx(), depth, bytes_of(z), VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL, false);
  EXPECT_EQ(
      as_vector<float>(read_image(ctx(), depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL)),
      z);
}

TEST_F(ImageTest, GeneratedMipsOfSrgbImagesAverageInLinearLight) {
  // A texel checker of black and white: the mean in linear light is 0.5, which
  // is sRGB 188; averaging the encoded bytes would give 128 (too dark, the
  // classic gamma-space mip error that darkens fine detail at a distance).
  constexpr uint32_t size = 8;
  Image image(ctx(), {.width = size,
                      .height = size,
                      .mip_levels = full_mip_count(size, size),
                      .format = VK_FORMAT_R8G8B8A8_SRGB,
                      .usage = k_rw,
                      .name = "srgb_checker"});
  std::vector<uint8_t> level0(size * size * 4);
  for (uint32_t y = 0; y < size; ++y)
    for (uint32_t x = 0; x < size; ++x)
      for (uint32_t c = 0; c < 4; ++c) level0[(y * size + x) * 4 + c] = c == 3 || (x + y) % 2 ? 255 : 0;
  upload_image(ctx(), image, bytes_of(level0), k_read, true);
  for (uint32_t mip = 1; mip < image.mip_levels(); ++mip) {
    const auto got = read_image(ctx(), image, k_read, mip);
    for (size_t i = 0; i < got.size(); i += 4)
      for (size_t c = 0; c < 3; ++c) {
        const int v = std::to_integer<int>(got[i + c]);
        ASSERT_NEAR(v, 188, 2) << "mip " << mip << " byte " << i + c;
      }
  }
}
