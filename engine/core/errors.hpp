#pragma once
// Vulkan error reporting: every failing vk* call becomes a VulkanError whose
// message names the operation, the VkResult and what the user can do about it.
#include <vulkan/vulkan_core.h>

#include <stdexcept>
#include <string>
#include <string_view>

namespace skyglass::core {

/// A Vulkan call failed. `what()` reads "<operation> failed: VK_ERROR_... (<hint>)".
class VulkanError : public std::runtime_error {
 public:
  VulkanError(const std::string& message, VkResult result);
  VkResult result() const noexcept { return result_; }

 private:
  VkResult result_;
};

/// "VK_ERROR_OUT_OF_DEVICE_MEMORY"; "VkResult(<n>)" for codes this build does not know.
const char* to_string(VkResult result);

/// What a user can do about `result`, or an empty string when there is nothing useful to say.
const char* result_hint(VkResult result);

/// Throws VulkanError when `r` is an error code (negative). Positive status codes
/// (VK_INCOMPLETE, VK_TIMEOUT, VK_NOT_READY, ...) are not errors: callers that care
/// about them inspect the result themselves.
void vk_check(VkResult r, std::string_view what);

}  // namespace skyglass::core
