// Live Vulkan object counts: every wrapper in engine/core counts its objects
// in and out, so a leak shows up as a count that does not come back.
#include "engine/core/object_counts.hpp"

#include <gtest/gtest.h>

#include <utility>

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "engine/core/sampler.hpp"
#include "tests/support/vulkan_test.hpp"

using namespace skyglass;
using namespace skyglass::core;

namespace {

class ObjectCountsTest : public test::VulkanTest {};

TEST_F(ObjectCountsTest, WrappersCountTheirObjectsInAndOut) {
  const ObjectCounts before = live_objects();
  {
    Buffer buffer(ctx(), 4096, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal, "counted buffer");
    Image image(ctx(), {.width = 8,
                        .height = 8,
                        .format = VK_FORMAT_R8G8B8A8_UNORM,
                        .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                        .name = "counted image"});
    Sampler sampler(ctx(), VK_FILTER_LINEAR, VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                    VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                    VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
    const ObjectCounts during = live_objects();
    EXPECT_EQ(during[ObjectKind::Buffer], before[ObjectKind::Buffer] + 1);
    EXPECT_EQ(during[ObjectKind::Image], before[ObjectKind::Image] + 1);
    EXPECT_EQ(during[ObjectKind::ImageView], before[ObjectKind::ImageView] + 1);
    EXPECT_EQ(during[ObjectKind::Sampler], before[ObjectKind::Sampler] + 1);
    EXPECT_GE(during[ObjectKind::DeviceMemory], before[ObjectKind::DeviceMemory]);

    // A move hands the object over without counting it twice.
    Buffer moved = std::move(buffer);
    Sampler moved_sampler = std::move(sampler);
    EXPECT_EQ(live_objects()[ObjectKind::Buffer], during[ObjectKind::Buffer]);
    EXPECT_EQ(live_objects()[ObjectKind::Sampler], during[ObjectKind::Sampler]);
  }
  EXPECT_EQ(live_objects()[ObjectKind::Buffer], before[ObjectKind::Buffer]);
  EXPECT_EQ(live_objects()[ObjectKind::Image], before[ObjectKind::Image]);
  EXPECT_EQ(live_objects()[ObjectKind::ImageView], before[ObjectKind::ImageView]);
  EXPECT_EQ(live_objects()[ObjectKind::Sampler], before[ObjectKind::Sampler]);
  EXPECT_FALSE(live_objects().describe().empty());
}

}  // namespace
