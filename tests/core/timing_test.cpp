// GpuTimer and WallClock: monotone timestamps around real work.
#include "engine/core/timing.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "engine/core/image.hpp"
#include "tests/support/vulkan_test.hpp"

using namespace skyglass;
using namespace skyglass::core;

namespace {
class TimingTest : public test::VulkanTest {};
}  // namespace

TEST_F(TimingTest, GpuTimerIsMonotoneAroundClears) {
  Image target(ctx(), {.width = 512,
                       .height = 512,
                       .format = VK_FORMAT_R16G16B16A16_SFLOAT,
                       .usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                       .name = "clear.target"});
  GpuTimer timer(ctx(), 8);
  ctx().immediate([&](VkCommandBuffer cmd) {
    timer.reset(cmd);
    EXPECT_EQ(timer.write(cmd), 0u);
    VkImageMemoryBarrier2 to_dst{};
    to_dst.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2;
    to_dst.srcStageMask = VK_PIPELINE_STAGE_2_NONE;
    to_dst.dstStageMask = VK_PIPELINE_STAGE_2_CLEAR_BIT;
    to_dst.dstAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    to_dst.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    to_dst.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    to_dst.srcQueueFamilyIndex = to_dst.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    to_dst.image = target.handle();
    to_dst.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkDependencyInfo dep{};
    dep.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO;
    dep.imageMemoryBarrierCount = 1;
    dep.pImageMemoryBarriers = &to_dst;
    vkCmdPipelineBarrier2(cmd, &dep);
    for (float v : {0.25f, 0.5f, 1.0f}) {
      const VkClearColorValue color{{v, v, v, 1.0f}};
      const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
      // The timer's full barrier after each timestamp also orders clear after clear.
      vkCmdClearColorImage(cmd, target.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &color, 1,
                           &range);
      timer.write(cmd);
    }
  });
  const std::vector<double> ms = timer.read_ms();
  ASSERT_EQ(ms.size(), 4u);
  EXPECT_EQ(ms[0], 0.0);
  for (size_t i = 1; i < ms.size(); ++i) EXPECT_GE(ms[i], ms[i - 1]) << "timestamp " << i;
  EXPECT_GT(ms.back(), 0.0);  // three 512x512 clears take measurable time
  EXPECT_LT(ms.back(), 5000.0);
}

TEST_F(TimingTest, GpuTimerRejectsTooManyTimestamps) {
  GpuTimer timer(ctx(), 2);
  ctx().immediate([&](VkCommandBuffer cmd) {
    timer.reset(cmd);
    timer.write(cmd);
    timer.write(cmd);
    EXPECT_THROW(timer.write(cmd), std::out_of_range);
  });
  EXPECT_EQ(timer.read_ms().size(), 2u);
  EXPECT_THROW(GpuTimer(ctx(), 0), std::invalid_argument);
}

TEST(WallClock, MeasuresSleeps) {
  WallClock clock;
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const double first = clock.elapsed_ms();
  EXPECT_GE(first, 20.0);
  EXPECT_LT(first, 2000.0);
  clock.restart();
  EXPECT_LT(clock.elapsed_ms(), first);
}
