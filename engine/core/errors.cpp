#include "engine/core/errors.hpp"

namespace skyglass::core {

VulkanError::VulkanError(const std::string& message, VkResult result)
    : std::runtime_error(message), result_(result) {}

const char* to_string(VkResult result) {
  switch (result) {
#define SKYGLASS_RESULT(name) \
  case name: return #name;
    SKYGLASS_RESULT(VK_SUCCESS)
    SKYGLASS_RESULT(VK_NOT_READY)
    SKYGLASS_RESULT(VK_TIMEOUT)
    SKYGLASS_RESULT(VK_EVENT_SET)
    SKYGLASS_RESULT(VK_EVENT_RESET)
    SKYGLASS_RESULT(VK_INCOMPLETE)
    SKYGLASS_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
    SKYGLASS_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    SKYGLASS_RESULT(VK_ERROR_INITIALIZATION_FAILED)
    SKYGLASS_RESULT(VK_ERROR_DEVICE_LOST)
    SKYGLASS_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
    SKYGLASS_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
    SKYGLASS_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
    SKYGLASS_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
    SKYGLASS_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
    SKYGLASS_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
    SKYGLASS_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
    SKYGLASS_RESULT(VK_ERROR_FRAGMENTED_POOL)
    SKYGLASS_RESULT(VK_ERROR_UNKNOWN)
    SKYGLASS_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
    SKYGLASS_RESULT(VK_ERROR_INVALID_EXTERNAL_HANDLE)
    SKYGLASS_RESULT(VK_ERROR_FRAGMENTATION)
    SKYGLASS_RESULT(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
    SKYGLASS_RESULT(VK_PIPELINE_COMPILE_REQUIRED)
    SKYGLASS_RESULT(VK_ERROR_SURFACE_LOST_KHR)
    SKYGLASS_RESULT(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
    SKYGLASS_RESULT(VK_SUBOPTIMAL_KHR)
    SKYGLASS_RESULT(VK_ERROR_OUT_OF_DATE_KHR)
    SKYGLASS_RESULT(VK_ERROR_VALIDATION_FAILED_EXT)
    SKYGLASS_RESULT(VK_ERROR_INVALID_SHADER_NV)
#undef SKYGLASS_RESULT
    default: break;
  }
  thread_local std::string unknown;
  unknown = "VkResult(" + std::to_string(static_cast<int>(result)) + ")";
  return unknown.c_str();
}

const char* result_hint(VkResult result) {
  switch (result) {
    case VK_ERROR_OUT_OF_DEVICE_MEMORY:
      return "GPU memory exhausted: lower the resolution, the LUT sizes or the number of "
             "frames in flight";
    case VK_ERROR_OUT_OF_HOST_MEMORY:
      return "host memory exhausted: close other applications or lower the resolution";
    case VK_ERROR_DEVICE_LOST:
      return "the GPU reset or the driver crashed: rerun with SKYGLASS_VALIDATION=1 and check "
             "the driver log (dmesg)";
    case VK_ERROR_INITIALIZATION_FAILED:
      return "the driver failed to initialise: check that the Vulkan driver is installed "
             "(vulkaninfo --summary)";
    case VK_ERROR_INCOMPATIBLE_DRIVER:
      return "no driver supports the requested Vulkan version: Skyglass needs Vulkan 1.3 "
             "(Mesa >= 22 lavapipe or a current GPU driver)";
    case VK_ERROR_LAYER_NOT_PRESENT:
      return "a requested layer is missing: install vulkan-validationlayers or unset "
             "SKYGLASS_VALIDATION";
    case VK_ERROR_EXTENSION_NOT_PRESENT:
      return "the driver lacks a required extension: update the driver";
    case VK_ERROR_FEATURE_NOT_PRESENT:
      return "the device lacks a required feature: choose another device with SKYGLASS_DEVICE";
    case VK_ERROR_FORMAT_NOT_SUPPORTED:
      return "the device cannot use this format for this usage: choose another format";
    case VK_ERROR_TOO_MANY_OBJECTS:
      return "a driver object limit was reached (for example maxMemoryAllocationCount)";
    case VK_ERROR_MEMORY_MAP_FAILED:
      return "mapping host-visible memory failed: the host may be out of address space";
    case VK_ERROR_FRAGMENTED_POOL:
    case VK_ERROR_OUT_OF_POOL_MEMORY:
      return "a descriptor pool is exhausted: size the pool for the number of sets";
    default: return "";
  }
}

void vk_check(VkResult r, std::string_view what) {
  if (r >= 0) return;
  std::string message = std::string(what) + " failed: " + to_string(r);
  if (const char* hint = result_hint(r); hint[0] != '\0') message += std::string(" (") + hint + ")";
  throw VulkanError(message, r);
}

}  // namespace skyglass::core
