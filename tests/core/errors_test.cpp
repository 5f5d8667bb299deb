// vk_check messages: operation, code and an actionable hint; status codes pass.
#include "engine/core/errors.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace skyglass::core;

TEST(Errors, VkCheckNamesOperationCodeAndHint) {
  try {
    vk_check(VK_ERROR_OUT_OF_DEVICE_MEMORY, "vkAllocateMemory 'gbuffer.albedo'");
    FAIL() << "vk_check did not throw";
  } catch (const VulkanError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.result(), VK_ERROR_OUT_OF_DEVICE_MEMORY);
    EXPECT_EQ(
        what.rfind("vkAllocateMemory 'gbuffer.albedo' failed: VK_ERROR_OUT_OF_DEVICE_MEMORY (", 0),
        0u)
        << what;
    EXPECT_NE(what.find("lower the resolution"), std::string::npos) << what;
  }
}

TEST(Errors, VkCheckPassesSuccessAndStatusCodes) {
  EXPECT_NO_THROW(vk_check(VK_SUCCESS, "x"));
  EXPECT_NO_THROW(vk_check(VK_INCOMPLETE, "x"));
  EXPECT_NO_THROW(vk_check(VK_TIMEOUT, "x"));
  EXPECT_THROW(vk_check(VK_ERROR_DEVICE_LOST, "x"), VulkanError);
  EXPECT_THROW(vk_check(VK_ERROR_UNKNOWN, "x"), std::runtime_error);
}

TEST(Errors, ToStringCoversKnownAndUnknownCodes) {
  EXPECT_STREQ(to_string(VK_ERROR_DEVICE_LOST), "VK_ERROR_DEVICE_LOST");
  EXPECT_STREQ(to_string(static_cast<VkResult>(-123456)), "VkResult(-123456)");
  try {
    vk_check(static_cast<VkResult>(-123456), "vkFoo");
  } catch (const VulkanError& e) {
    EXPECT_STREQ(e.what(), "vkFoo failed: VkResult(-123456)");  // no hint, no empty parens
  }
}
