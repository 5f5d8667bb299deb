#include "engine/core/validation.hpp"

#include <cstdio>

#include "engine/core/errors.hpp"

namespace skyglass::core {

namespace {
// Beyond this many distinct messages we stop remembering what was printed (memory bound).
constexpr size_t k_max_printed = 4096;
}  // namespace

ValidationMessenger::~ValidationMessenger() {
  detach();
}

VkDebugUtilsMessengerCreateInfoEXT ValidationMessenger::create_info() {
  VkDebugUtilsMessengerCreateInfoEXT info{};
  info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
  // INFO is counted but not printed; VERBOSE is loader chatter and not even counted.
  info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_SEVERITY_INFO_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = &ValidationMessenger::callback;
  info.pUserData = this;
  return info;
}

void ValidationMessenger::attach(VkInstance instance) {
  detach();
  // An extension entry point: the loader does not export it, so fetch it.
  auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
  if (!create)
    throw VulkanError("vkCreateDebugUtilsMessengerEXT is missing: enable VK_EXT_debug_utils",
                      VK_ERROR_EXTENSION_NOT_PRESENT);
  VkDebugUtilsMessengerCreateInfoEXT info = create_info();
  vk_check(create(instance, &info, nullptr, &messenger_), "vkCreateDebugUtilsMessengerEXT");
  instance_ = instance;
}

void ValidationMessenger::detach() {
  if (messenger_ == VK_NULL_HANDLE) return;
  auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
  if (destroy) destroy(instance_, messenger_, nullptr);
  messenger_ = VK_NULL_HANDLE;
  instance_ = VK_NULL_HANDLE;
}

std::vector<std::string> ValidationMessenger::messages() const {
  std::lock_guard lock(mutex_);
  return messages_;
}

void ValidationMessenger::reset() {
  std::lock_guard lock(mutex_);
  errors_ = 0;
  warnings_ = 0;
  infos_ = 0;
  messages_.clear();
  pending_fatal_.clear();
}

void ValidationMessenger::throw_if_fatal() {
  std::string failure;
  {
    std::lock_guard lock(mutex_);
    failure.swap(pending_fatal_);
  }
  if (!failure.empty()) throw ValidationFailure("validation failed: " + failure);
}

void ValidationMessenger::record(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                 const char* text) {
  const bool is_error = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) != 0;
  const bool is_warning = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) != 0;
  if (!is_error && !is_warning) {
    if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_INFO_BIT_EXT) ++infos_;
    return;
  }
  ++(is_error ? errors_ : warnings_);
  std::string message = std::string(is_error ? "error: " : "warning: ") + (text ? text : "");
  std::lock_guard lock(mutex_);
  if (messages_.size() < k_max_messages) messages_.push_back(message);
  if (fatal_ && pending_fatal_.empty()) pending_fatal_ = message;
  // Print each distinct message once, so a per-frame error does not flood the log.
  if (printed_.size() < k_max_printed && printed_.insert(message).second)
    std::fprintf(stderr, "[validation] %s\n", message.c_str());
}

VKAPI_ATTR VkBool32 VKAPI_CALL ValidationMessenger::callback(
    VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT /*types*/,
    const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  // Exceptions must not cross the driver: swallow everything (bad_alloc included).
  try {
    static_cast<ValidationMessenger*>(user)->record(severity, data ? data->pMessage : nullptr);
  } catch (...) {
  }
  return VK_FALSE;  // never abort the call that triggered the message
}

}  // namespace skyglass::core
