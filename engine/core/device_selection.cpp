#include "engine/core/device_selection.hpp"

#include <algorithm>
#include <cctype>
#include <optional>
#include <stdexcept>
#include <vector>

#include "engine/core/errors.hpp"

namespace skyglass::core {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

int type_rank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
    default: return 0;
  }
}

// The queue family we need: graphics and compute together (one queue keeps sync simple);
// among those, prefer one with timestamps for GpuTimer.
std::optional<uint32_t> find_queue_family(VkPhysicalDevice device) {
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
  std::optional<uint32_t> found;
  constexpr VkQueueFlags wanted = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  for (uint32_t i = 0; i < count; ++i) {
    if ((families[i].queueFlags & wanted) != wanted) continue;
    if (families[i].timestampValidBits > 0) return i;
    if (!found) found = i;
  }
  return found;
}

std::string describe(const VkPhysicalDeviceProperties& p) {
  return std::string("'") + p.deviceName + "' (" + to_string(p.deviceType) + ", Vulkan " +
         std::to_string(VK_API_VERSION_MAJOR(p.apiVersion)) + "." +
         std::to_string(VK_API_VERSION_MINOR(p.apiVersion)) + ")";
}

}  // namespace

const char* to_string(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
    default: return "other";
  }
}

DeviceChoice choose_physical_device(VkInstance instance, const std::string& name) {
  uint32_t count = 0;
  vk_check(vkEnumeratePhysicalDevices(instance, &count, nullptr), "vkEnumeratePhysicalDevices");
  std::vector<VkPhysicalDevice> devices(count);
  vk_check(vkEnumeratePhysicalDevices(instance, &count, devices.data()),
           "vkEnumeratePhysicalDevices");
  devices.resize(count);
  if (devices.empty())
    throw std::runtime_error(
        "no Vulkan device found: install mesa-vulkan-drivers (lavapipe) or a GPU driver");

  const std::string wanted = lower(name);
  std::string listing, rejected;
  DeviceChoice best;
  int best_rank = -1;
  bool name_matched = false;
  for (VkPhysicalDevice device : devices) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(device, &p);
    listing += "\n  " + describe(p);
    if (!wanted.empty() && lower(p.deviceName).find(wanted) == std::string::npos) continue;
    name_matched = true;
    if (p.apiVersion < VK_API_VERSION_1_3) {
      rejected += "\n  " + describe(p) + ": needs Vulkan 1.3";
      continue;
    }
    const std::optional<uint32_t> family = find_queue_family(device);
    if (!family) {
      rejected += "\n  " + describe(p) + ": no queue family with graphics and compute";
      continue;
    }
    if (type_rank(p.deviceType) > best_rank) {
      best_rank = type_rank(p.deviceType);
      best = {device, *family};
    }
  }
  if (!wanted.empty() && !name_matched)
    throw std::runtime_error("no Vulkan device matches SKYGLASS_DEVICE / device_name '" + name +
                             "'; available devices:" + listing);
  if (best.device == VK_NULL_HANDLE)
    throw std::runtime_error(
        "no suitable Vulkan device (Skyglass needs Vulkan 1.3 with a "
        "graphics+compute queue):" +
        rejected + "\nupdate the driver (Mesa >= 22.3 for lavapipe)");
  return best;
}

}  // namespace skyglass::core
