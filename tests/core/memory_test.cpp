// MemoryAllocator through real resources: sub-allocation, dedicated allocations,
// stats back to baseline, host-visible types, and the budget.
#include "engine/core/memory.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "tests/support/vulkan_test.hpp"

using namespace skyglass;
using namespace skyglass::core;

namespace {

class MemoryTest : public test::VulkanTest {
 protected:
  void TearDown() override {
    ctx().memory().set_budget(0);  // the context is shared by every test in the process
    VulkanTest::TearDown();
  }
};

constexpr VkBufferUsageFlags k_storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;

}  // namespace

TEST_F(MemoryTest, StatsReturnToBaselineAfterFreeing) {
  MemoryAllocator& memory = ctx().memory();
  const MemoryAllocator::Stats baseline = memory.stats();
  {
    std::vector<Buffer> buffers;
    for (int i = 0; i < 20; ++i)
      buffers.emplace_back(ctx(), 1000 + 4096 * i, k_storage, MemoryUsage::DeviceLocal,
                           "small." + std::to_string(i));
    Buffer big(ctx(), 40ull << 20, k_storage, MemoryUsage::DeviceLocal, "big");  // dedicated
    Image image(ctx(), {.width = 256,
                        .height = 256,
                        .format = VK_FORMAT_R16G16B16A16_SFLOAT,
                        .usage = VK_IMAGE_USAGE_SAMPLED_BIT,
                        .name = "img"});
    Buffer staging(ctx(), 1 << 16, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::Upload, "stage");

    const MemoryAllocator::Stats s = memory.stats();
    EXPECT_EQ(s.allocation_count, baseline.allocation_count + 23);
    EXPECT_EQ(s.dedicated_count, baseline.dedicated_count + 1);
    EXPECT_TRUE(big.allocation().dedicated);
    EXPECT_EQ(big.allocation().block, UINT32_MAX);
    EXPECT_FALSE(buffers[0].allocation().dedicated);
    // Small buffers share one block; the image sits in a different (optimal) block.
    EXPECT_EQ(buffers[0].allocation().memory, buffers[19].allocation().memory);
    EXPECT_NE(image.allocation().memory, buffers[0].allocation().memory);
    EXPECT_GE(s.used_bytes, baseline.used_bytes + (40ull << 20) + 256 * 256 * 8);
    EXPECT_GE(s.reserved_bytes, s.used_bytes);
    EXPECT_GE(s.block_count, baseline.block_count + 2);
  }
  const MemoryAllocator::Stats after = memory.stats();
  EXPECT_EQ(after.allocation_count, baseline.allocation_count);
  EXPECT_EQ(after.used_bytes, baseline.used_bytes);
  EXPECT_EQ(after.reserved_bytes, baseline.reserved_bytes);  // empty blocks were released
  EXPECT_EQ(after.block_count, baseline.block_count);
  EXPECT_EQ(after.dedicated_count, baseline.dedicated_count);
}

TEST_F(MemoryTest, SubAllocationsDoNotOverlapAndRespectAlignment) {
  std::vector<Buffer> buffers;
  for (int i = 0; i < 16; ++i)
    buffers.emplace_back(ctx(), 100 + 37 * i, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                         MemoryUsage::Upload, "ubo." + std::to_string(i));
  const VkDeviceSize alignment = ctx().limits().minUniformBufferOffsetAlignment;
  for (size_t i = 0; i < buffers.size(); ++i) {
    const Allocation& a = buffers[i].allocation();
    EXPECT_EQ(a.offset % alignment, 0u);
    for (size_t j = i + 1; j < buffers.size(); ++j) {
      const Allocation& b = buffers[j].allocation();
      if (a.memory != b.memory) continue;
      EXPECT_TRUE(a.offset + a.size <= b.offset || b.offset + b.size <= a.offset)
          << i << " overlaps " << j;
    }
  }
}

TEST_F(MemoryTest, HostUsagesGetCoherentMappedTypes) {
  const VkPhysicalDeviceMemoryProperties& props = ctx().memory().properties();
  for (MemoryUsage usage : {MemoryUsage::Upload, MemoryUsage::Readback}) {
    Buffer b(ctx(), 1024, VK_BUFFER_USAGE_TRANSFER_DST_BIT, usage, "host");
    ASSERT_NE(b.mapped(), nullptr);
    const VkMemoryPropertyFlags flags = props.memoryTypes[b.allocation().memory_type].propertyFlags;
    EXPECT_TRUE(flags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT);
    EXPECT_TRUE(flags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    static_cast<volatile std::byte*>(b.mapped())[1023] = std::byte{1};  // mapping covers it all
  }
}

TEST_F(MemoryTest, BudgetExceededNamesResourceAndSizeThenRecovers) {
  MemoryAllocator& memory = ctx().memory();
  const uint64_t in_use = memory.stats().used_bytes;
  memory.set_budget(in_use + (8ull << 20));
  std::optional<Buffer> fits(std::in_place, ctx(), 4ull << 20, k_storage, MemoryUsage::DeviceLocal,
                             "fits");
  const MemoryAllocator::Stats before = memory.stats();
  try {
    Buffer too_big(ctx(), 6ull << 20, k_storage, MemoryUsage::DeviceLocal, "scattering.lut");
    FAIL() << "the budget was not enforced";
  } catch (const OutOfBudget& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("scattering.lut"), std::string::npos) << what;
    EXPECT_NE(what.find("6.0 MiB"), std::string::npos) << what;
    EXPECT_NE(what.find(std::to_string(6ull << 20)), std::string::npos) << what;
    EXPECT_EQ(e.result(), VK_ERROR_OUT_OF_DEVICE_MEMORY);
  }
  // Nothing leaked by the failed attempt, and the allocator keeps working.
  EXPECT_EQ(memory.stats().allocation_count, before.allocation_count);
  EXPECT_EQ(memory.stats().used_bytes, before.used_bytes);
  Buffer small(ctx(), 1ull << 20, k_storage, MemoryUsage::DeviceLocal, "small");
  fits.reset();
  Buffer now_fits(ctx(), 6ull << 20, k_storage, MemoryUsage::DeviceLocal, "scattering.lut");
  EXPECT_TRUE(now_fits.allocation().valid());
  memory.set_budget(0);
  Buffer unlimited(ctx(), 16ull << 20, k_storage, MemoryUsage::DeviceLocal, "unlimited");
  EXPECT_TRUE(unlimited.allocation().valid());
}

TEST_F(MemoryTest, FreeingForeignAllocationThrows) {
  Allocation bogus;
  bogus.memory = reinterpret_cast<VkDeviceMemory>(uint64_t{0x1234});
  bogus.block = 9999;
  EXPECT_THROW(ctx().memory().free(bogus), std::invalid_argument);
  EXPECT_NO_THROW(ctx().memory().free(Allocation{}));  // invalid allocations are a no-op
}
