#pragma once
// Physical-device choice, kept apart from Context so the ranking rules read in one place.
#include <vulkan/vulkan_core.h>

#include <cstdint>
#include <string>

namespace skyglass::core {

struct DeviceChoice {
  VkPhysicalDevice device = VK_NULL_HANDLE;
  uint32_t queue_family = 0;
};

/// Best device with Vulkan 1.3 and a GRAPHICS|COMPUTE queue: discrete, then integrated,
/// then virtual, then CPU. A non-empty `name` picks by case-insensitive substring instead.
/// Throws std::runtime_error listing the devices when nothing fits.
DeviceChoice choose_physical_device(VkInstance instance, const std::string& name);

const char* to_string(VkPhysicalDeviceType type);

}  // namespace skyglass::core
