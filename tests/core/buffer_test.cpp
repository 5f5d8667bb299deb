// Buffers and buffer transfers: random bytes survive upload -> device -> readback.
#include "engine/core/buffer.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <vector>

#include "engine/core/transfer.hpp"
#include "tests/support/vulkan_test.hpp"

using namespace skyglass;
using namespace skyglass::core;

namespace {

class BufferTest : public test::VulkanTest {};

std::vector<std::byte> random_bytes(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<std::byte> bytes(n);
  for (std::byte& b : bytes) b = static_cast<std::byte>(rng() & 0xff);
  return bytes;
}

}  // namespace

TEST_F(BufferTest, DeviceLocalRoundTripOfRandomBytes) {
  constexpr VkDeviceSize size = (1 << 20) + 13;  // not a multiple of anything nice
  Buffer buffer(ctx(), size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                MemoryUsage::DeviceLocal, "roundtrip");
  EXPECT_EQ(buffer.mapped(), nullptr);
  const auto data = random_bytes(size, 1);
  upload_buffer(ctx(), buffer, data);
  EXPECT_EQ(read_buffer(ctx(), buffer), data);

  // A partial overwrite at an offset changes exactly that range.
  const auto patch = random_bytes(1000, 2);
  upload_buffer(ctx(), buffer, patch, 4096);
  const auto back = read_buffer(ctx(), buffer, 4000, 1200);
  ASSERT_EQ(back.size(), 1200u);
  EXPECT_TRUE(std::equal(back.begin(), back.begin() + 96, data.begin() + 4000));
  EXPECT_TRUE(std::equal(back.begin() + 96, back.begin() + 1096, patch.begin()));
  EXPECT_TRUE(std::equal(back.begin() + 1096, back.end(), data.begin() + 5096));
}

TEST_F(BufferTest, HostVisibleBuffersAreMappedAndCoherent) {
  Buffer upload(ctx(), 4096, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::Upload, "up");
  Buffer readback(ctx(), 4096, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback, "down");
  ASSERT_NE(upload.mapped(), nullptr);
  ASSERT_NE(readback.mapped(), nullptr);
  const auto data = random_bytes(4096, 3);
  upload_buffer(ctx(), upload, data);  // through the mapping
  ctx().immediate([&](VkCommandBuffer cmd) {
    const VkBufferCopy region{0, 0, 4096};
    vkCmdCopyBuffer(cmd, upload.handle(), readback.handle(), 1, &region);
  });
  EXPECT_EQ(read_buffer(ctx(), readback), data);  // barrier to host, then the mapping
}

TEST_F(BufferTest, OutOfRangeUploadIsRejectedWithTheName) {
  Buffer buffer(ctx(), 64, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::DeviceLocal,
                "small.constants");
  const auto data = random_bytes(65, 4);
  try {
    upload_buffer(ctx(), buffer, data);
    FAIL() << "no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("small.constants"), std::string::npos) << e.what();
  }
  EXPECT_THROW(upload_buffer(ctx(), buffer, std::span(data).first(8), 60), std::out_of_range);
  EXPECT_THROW(read_buffer(ctx(), buffer), std::invalid_argument);  // no TRANSFER_SRC usage
}

TEST_F(BufferTest, ZeroSizeIsRejectedWithTheName) {
  try {
    Buffer buffer(ctx(), 0, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::DeviceLocal,
                  "empty.ssbo");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("empty.ssbo"), std::string::npos) << e.what();
  }
}

TEST_F(BufferTest, MoveTransfersOwnership) {
  const auto before = ctx().memory().stats();
  Buffer a(ctx(), 256, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUsage::Upload, "moved");
  const VkBuffer handle = a.handle();
  Buffer b = std::move(a);
  EXPECT_EQ(a.handle(), VK_NULL_HANDLE);
  EXPECT_EQ(b.handle(), handle);
  EXPECT_EQ(b.name(), "moved");
  Buffer c;
  c = std::move(b);
  EXPECT_EQ(c.handle(), handle);
  EXPECT_EQ(ctx().memory().stats().allocation_count, before.allocation_count + 1);
  c = Buffer();  // move-assigning an empty buffer frees the old one
  EXPECT_EQ(ctx().memory().stats().allocation_count, before.allocation_count);
}
