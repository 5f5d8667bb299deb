// Proof that the validation check in every Vulkan test is live: invalid usage and a
// synchronization hazard are both caught, and fatal mode turns them into exceptions.
#include "engine/core/validation.hpp"

#include <gtest/gtest.h>

#include <string>

#include "engine/core/buffer.hpp"
#include "tests/support/vulkan_test.hpp"

using namespace skyglass;
using namespace skyglass::core;

namespace {

class ValidationTest : public test::VulkanTest {
 protected:
  void TearDown() override {
    ctx().validation().set_fatal(false);
    VulkanTest::TearDown();
  }
};

bool any_contains(const std::vector<std::string>& messages, const std::string& needle) {
  for (const std::string& m : messages)
    if (m.find(needle) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_F(ValidationTest, InvalidUsageIsCounted) {
  ValidationMessenger& v = ctx().validation();
  ASSERT_EQ(v.error_count(), 0u);
  VkBufferCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
  info.size = 0;  // VUID-VkBufferCreateInfo-size-00912: size must be > 0
  info.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  VkBuffer buffer = VK_NULL_HANDLE;
  testing::internal::CaptureStderr();
  vkCreateBuffer(ctx().device(), &info, nullptr, &buffer);
  const std::string log = testing::internal::GetCapturedStderr();
  if (buffer) vkDestroyBuffer(ctx().device(), buffer, nullptr);
  EXPECT_GT(v.error_count(), 0u);
  EXPECT_TRUE(any_contains(v.messages(), "VUID-VkBufferCreateInfo-size-00912"));
  EXPECT_NE(log.find("[validation] error: "), std::string::npos) << log;
  v.reset();  // expected errors: keep the fixture's check clean
  EXPECT_EQ(v.error_count(), 0u);
  EXPECT_TRUE(v.messages().empty());
}

TEST_F(ValidationTest, SynchronizationHazardIsCounted) {
  Buffer buffer(ctx(), 4096, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::DeviceLocal, "hazard");
  testing::internal::CaptureStderr();  // the expected message is printed; keep the log tidy
  ctx().immediate([&](VkCommandBuffer cmd) {
    vkCmdFillBuffer(cmd, buffer.handle(), 0, VK_WHOLE_SIZE, 1);
    vkCmdFillBuffer(cmd, buffer.handle(), 0, VK_WHOLE_SIZE, 2);  // no barrier: write-after-write
  });
  testing::internal::GetCapturedStderr();
  ValidationMessenger& v = ctx().validation();
  EXPECT_GT(v.error_count(), 0u);
  EXPECT_TRUE(any_contains(v.messages(), "SYNC-HAZARD-WRITE-AFTER-WRITE"));
  v.reset();
}

TEST_F(ValidationTest, FatalModeThrowsFromSubmitAndWait) {
  Buffer buffer(ctx(), 4096, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::DeviceLocal, "fatal");
  ValidationMessenger& v = ctx().validation();
  v.set_fatal(true);
  testing::internal::CaptureStderr();
  try {
    ctx().immediate([&](VkCommandBuffer cmd) {
      vkCmdFillBuffer(cmd, buffer.handle(), 0, VK_WHOLE_SIZE, 1);
      vkCmdFillBuffer(cmd, buffer.handle(), 0, VK_WHOLE_SIZE, 2);
    });
    testing::internal::GetCapturedStderr();
    FAIL() << "fatal validation did not throw";
  } catch (const ValidationFailure& e) {
    testing::internal::GetCapturedStderr();
    EXPECT_NE(std::string(e.what()).find("SYNC-HAZARD-WRITE-AFTER-WRITE"), std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(v.throw_if_fatal());  // thrown once, then cleared
  v.reset();
  v.set_fatal(false);
  EXPECT_NO_THROW(ctx().immediate([](VkCommandBuffer) {}));
}

TEST(ValidationMessenger, CountsBySeverityCapsMessagesAndFatalKeepsTheFirst) {
  ValidationMessenger v;
  v.set_fatal(true);
  testing::internal::CaptureStderr();
  v.record(VK_DEBUG_UTILS_MESSAGE_SEVERITY_INFO_BIT_EXT, "loader info");
  v.record(VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT, "first warning");
  for (int i = 0; i < 150; ++i)
    v.record(VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT, "same error");
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_EQ(v.info_count(), 1u);
  EXPECT_EQ(v.warning_count(), 1u);
  EXPECT_EQ(v.error_count(), 150u);
  EXPECT_EQ(v.messages().size(), ValidationMessenger::k_max_messages);
  EXPECT_EQ(v.messages().front(), "warning: first warning");
  // Printed once each, with the prefix; info is not printed.
  EXPECT_EQ(log, "[validation] warning: first warning\n[validation] error: same error\n");
  try {
    v.throw_if_fatal();
    FAIL() << "no exception";
  } catch (const ValidationFailure& e) {
    EXPECT_NE(std::string(e.what()).find("first warning"), std::string::npos) << e.what();
  }
  v.reset();
  EXPECT_EQ(v.error_count() + v.warning_count() + v.info_count(), 0u);
}
