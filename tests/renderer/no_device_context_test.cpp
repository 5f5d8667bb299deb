// core::NoDevice: the context the real frame graphs are declared on without a
// device. Objects are descriptions, host-visible buffers are real host memory
// (so the code that fills uniforms runs), and nothing can execute.
#include "engine/core/buffer.hpp"
#include "engine/core/context.hpp"
#include "engine/core/image.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>

namespace skyglass::core {
namespace {

TEST(NoDeviceContext, HasNoDeviceAndTheFeaturesItWasGiven) {
  NoDevice options;
  options.features.conditional_rendering = false;
  Context ctx(options);
  EXPECT_FALSE(ctx.has_device());
  EXPECT_FALSE(ctx.features().conditional_rendering);
  EXPECT_TRUE(ctx.features().buffer_device_address);
}

TEST(NoDeviceContext, BuffersAreDescriptionsAndHostBuffersAreWritable) {
  Context ctx{NoDevice{}};
  Buffer upload(ctx, 64, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUsage::Upload, "uniforms");
  EXPECT_EQ(upload.handle(), VK_NULL_HANDLE);
  EXPECT_EQ(upload.size(), 64u);
  EXPECT_EQ(upload.name(), "uniforms");
  ASSERT_NE(upload.mapped(), nullptr);
  std::memset(upload.mapped(), 0xab, 64);
  Buffer moved = std::move(upload);
  EXPECT_EQ(static_cast<const unsigned char*>(moved.mapped())[63], 0xab);
  Buffer local(ctx, 64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal, "local");
  EXPECT_EQ(local.mapped(), nullptr);
  EXPECT_THROW(Buffer(ctx, 0, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::Upload, "empty"), std::invalid_argument);
}

TEST(NoDeviceContext, ImagesAreValidatedDescriptions) {
  Context ctx{NoDevice{}};
  ImageCreateInfo info;
  info.width = 16;
  info.height = 8;
  info.format = VK_FORMAT_R8G8B8A8_UNORM;
  info.usage = VK_IMAGE_USAGE_SAMPLED_BIT;
  info.name = "texture";
  const Image image(ctx, info);
  EXPECT_EQ(image.handle(), VK_NULL_HANDLE);
  EXPECT_EQ(image.extent().width, 16u);
  info.mip_levels = 9;  // longer than the 5-level chain of 16x8
  EXPECT_THROW(Image(ctx, info), std::invalid_argument);
}

TEST(NoDeviceContext, OneShotWorkIsSkippedAndSubmissionsAreRefused) {
  Context ctx{NoDevice{}};
  bool recorded = false;
  EXPECT_EQ(ctx.immediate([&](VkCommandBuffer) { recorded = true; }), 0.0);
  EXPECT_FALSE(recorded);
  EXPECT_THROW(ctx.begin_commands(), std::logic_error);
  EXPECT_THROW(ctx.memory(), std::logic_error);
}

}  // namespace
}  // namespace skyglass::core
