#pragma once
// Validation-layer messages as data: counted by severity, kept for tests, printed
// once each to stderr. The callback never throws (it runs inside the driver); a
// fatal messenger records the first problem and throw_if_fatal() rethrows it later.
#include <vulkan/vulkan_core.h>

#include <atomic>
#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <string>
#include <unordered_set>
#include <vector>

namespace skyglass::core {

/// Thrown by ValidationMessenger::throw_if_fatal() with the first recorded message.
class ValidationFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Owns a VkDebugUtilsMessengerEXT once attach()ed. Thread-safe: the layer may call
/// the callback from any thread that calls into Vulkan.
class ValidationMessenger {
 public:
  ValidationMessenger() = default;
  ~ValidationMessenger();
  ValidationMessenger(const ValidationMessenger&) = delete;
  ValidationMessenger& operator=(const ValidationMessenger&) = delete;

  /// Create info pointing at this object; chain it into VkInstanceCreateInfo::pNext so
  /// messages from vkCreateInstance/vkDestroyInstance are caught too.
  VkDebugUtilsMessengerCreateInfoEXT create_info();
  /// Creates the messenger on `instance` (VK_EXT_debug_utils must be enabled).
  void attach(VkInstance instance);
  /// Destroys the messenger; call before vkDestroyInstance.
  void detach();
  bool attached() const { return messenger_ != VK_NULL_HANDLE; }

  uint32_t error_count() const { return errors_.load(); }
  uint32_t warning_count() const { return warnings_.load(); }
  uint32_t info_count() const { return infos_.load(); }
  /// Text of errors and warnings since the last reset(), oldest first, at most k_max_messages.
  std::vector<std::string> messages() const;
  /// Clears counts, kept messages and a pending fatal failure (not the print-once memory).
  void reset();

  /// When fatal, the first warning or error is kept and throw_if_fatal() throws it.
  void set_fatal(bool fatal) { fatal_.store(fatal); }
  bool fatal() const { return fatal_.load(); }
  /// Throws ValidationFailure if a fatal message is pending, then clears it.
  void throw_if_fatal();

  /// Called by the layer; public so tests can feed messages without a driver.
  void record(VkDebugUtilsMessageSeverityFlagBitsEXT severity, const char* text);

  static constexpr size_t k_max_messages = 100;

 private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL callback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                 VkDebugUtilsMessageTypeFlagsEXT types,
                                                 const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                 void* user);

  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  std::atomic<uint32_t> errors_{0}, warnings_{0}, infos_{0};
  std::atomic<bool> fatal_{false};
  mutable std::mutex mutex_;
  std::vector<std::string> messages_;
  std::string pending_fatal_;
  std::unordered_set<std::string> printed_;
};

}  // namespace skyglass::core
