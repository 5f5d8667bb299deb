#pragma once
// The Vulkan context: instance (+ validation), one physical device, one
// GRAPHICS|COMPUTE queue, the memory allocator, a pipeline cache kept on disk, and
// one-shot command submission for uploads, readbacks and tests.
#include <vulkan/vulkan_core.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/core/memory.hpp"
#include "engine/core/validation.hpp"

namespace skyglass::core {

struct ContextOptions {
  bool validation = false;          ///< VK_LAYER_KHRONOS_validation + debug messenger
  bool sync_validation = true;      ///< synchronization validation (only with validation)
  bool fatal_validation = false;    ///< first warning/error throws from submit_and_wait()
  std::string device_name;          ///< case-insensitive substring of the device name; empty = best
  std::string pipeline_cache_path;  ///< empty = no on-disk pipeline cache
  bool verbose = true;              ///< one line on stderr naming device, driver and Vulkan version
  uint64_t memory_budget_bytes = 0;  ///< MemoryAllocator::set_budget(); 0 = the device heaps' sizes only
  /// Further instance extensions, e.g. a window system's surface extensions
  /// (glfwGetRequiredInstanceExtensions); a missing one fails with its name.
  std::vector<std::string> instance_extensions;
  /// Further device extensions, e.g. VK_KHR_swapchain; a missing one fails with its name.
  std::vector<std::string> device_extensions;

  /// SKYGLASS_VALIDATION=1 (also true/on/yes), SKYGLASS_DEVICE=<substring>,
  /// SKYGLASS_PIPELINE_CACHE=<path> (default $XDG_CACHE_HOME or ~/.cache, then
  /// skyglass/pipeline_cache.bin), SKYGLASS_MEMORY_BUDGET_MIB=<MiB>.
  static ContextOptions from_environment();
};

/// Whether the environment variable `name` is set to 1, true, on or yes (any case).
bool env_true(const char* name);

/// SKYGLASS_MEMORY_BUDGET_MIB in bytes (0 when unset); std::invalid_argument
/// for a value that is not a positive number.
uint64_t memory_budget_from_environment();

struct DeviceInfo {
  std::string name, driver_name, driver_info;
  std::string api_version;  ///< "1.3.230"
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
  bool is_software = false;  ///< a CPU implementation (lavapipe, SwiftShader)
};

/// What the device was created with. The first group is required; the rest are
/// enabled only where the device supports them, so check before relying on one.
struct EnabledFeatures {
  // Required (Vulkan 1.3 / 1.2 / 1.0)
  bool dynamic_rendering = false, synchronization2 = false, maintenance4 = false;
  bool scalar_block_layout = false, host_query_reset = false, timeline_semaphore = false;
  bool independent_blend = false, fragment_stores_and_atomics = false;
  bool push_descriptor = false;  ///< VK_KHR_push_descriptor (device extension)
  // Optional
  bool shader_float16 = false, buffer_device_address = false, shader_int64 = false;
  bool sampler_anisotropy = false;
  bool storage_image_read_without_format = false, storage_image_write_without_format = false;
  /// VK_EXT_conditional_rendering (device extension + conditionalRendering feature):
  /// render-graph passes declared with conditional_on() need it.
  bool conditional_rendering = false;
};

/// Selects the Context without a device: for declaring render graphs on the CPU.
struct NoDevice {
  /// The features the declared frames may use (default: every optional one).
  EnabledFeatures features = all_features();
  static EnabledFeatures all_features();
};

class Context {
 public:
  explicit Context(const ContextOptions& options);
  /// A context with no instance and no device, so that the engine's real frame
  /// graphs can be declared and compiled in CPU tests (Filament's no-op backend):
  /// buffers, images, samplers and pipelines are created as descriptions only,
  /// host-visible buffers are backed by host memory, and one-shot command
  /// submissions (uploads, mip generation) are skipped. Nothing can execute:
  /// begin_commands() and submit_and_wait() throw std::logic_error.
  explicit Context(const NoDevice& no_device);
  /// False for a NoDevice context: Vulkan objects are then descriptions only.
  bool has_device() const { return device_ != VK_NULL_HANDLE; }
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_device_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queue_family() const { return queue_family_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  const VkPhysicalDeviceLimits& limits() const { return properties_.limits; }
  const DeviceInfo& info() const { return info_; }
  const EnabledFeatures& features() const { return features_; }
  const ContextOptions& options() const { return options_; }
  /// Device extensions enabled on top of Vulkan 1.3 core.
  const std::vector<std::string>& device_extensions() const { return device_extensions_; }
  /// Valid bits of timestamps on the queue (0 = no timestamps).
  uint32_t timestamp_valid_bits() const { return timestamp_valid_bits_; }

  bool has_feature_shader_float16() const { return features_.shader_float16; }
  bool has_feature_buffer_device_address() const { return features_.buffer_device_address; }
  bool has_feature_shader_int64() const { return features_.shader_int64; }
  bool has_feature_sampler_anisotropy() const { return features_.sampler_anisotropy; }
  bool has_feature_storage_image_read_without_format() const {
    return features_.storage_image_read_without_format;
  }
  bool has_feature_storage_image_write_without_format() const {
    return features_.storage_image_write_without_format;
  }

  /// vkCmdBegin/EndConditionalRenderingEXT on `predicate` (32-bit value at `offset`,
  /// zero discards the draws and dispatches in between). Throws std::logic_error
  /// when features().conditional_rendering is false.
  void cmd_begin_conditional_rendering(VkCommandBuffer cmd, VkBuffer predicate, VkDeviceSize offset) const;
  void cmd_end_conditional_rendering(VkCommandBuffer cmd) const;

  /// The device memory allocator; std::logic_error on a NoDevice context, which has none.
  MemoryAllocator& memory() {
    if (!memory_) throw std::logic_error("Context::memory: a NoDevice context allocates no device memory");
    return *memory_;
  }
  /// Always valid; counts stay 0 when validation is off.
  ValidationMessenger& validation() { return *validation_; }
  /// The messenger outlives the Context when held: lets tests read the messages that
  /// vkDestroyDevice emits (leaked objects) after the Context is gone.
  std::shared_ptr<ValidationMessenger> shared_validation() const { return validation_; }

  VkPipelineCache pipeline_cache() const { return pipeline_cache_; }
  /// Writes the cache to options().pipeline_cache_path atomically (no-op when empty).
  /// Also called by the destructor, which only warns on failure.
  void save_pipeline_cache();

  /// A primary command buffer in the recording state (ONE_TIME_SUBMIT) from the
  /// context's pool. Not thread-safe: record and submit from one thread at a time.
  VkCommandBuffer begin_commands();
  /// Ends `cmd` (do not call vkEndCommandBuffer yourself), submits it with a fence,
  /// waits, frees it and returns the wall-clock ms from submit to fence signalled.
  /// Then calls validation().throw_if_fatal().
  double submit_and_wait(VkCommandBuffer cmd);
  /// begin_commands() + record(cmd) + submit_and_wait(cmd).
  double immediate(const std::function<void(VkCommandBuffer)>& record);

  /// Names an object for validation messages and debuggers (no-op without debug utils).
  void set_debug_name(VkObjectType type, uint64_t handle, const std::string& name);

 private:
  void create_instance();
  void create_device();
  void create_pipeline_cache();
  void destroy() noexcept;

  ContextOptions options_;
  std::shared_ptr<ValidationMessenger> validation_;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties_{};
  DeviceInfo info_;
  EnabledFeatures features_;
  std::vector<std::string> device_extensions_;
  PFN_vkCmdBeginConditionalRenderingEXT begin_conditional_rendering_ = nullptr;
  PFN_vkCmdEndConditionalRenderingEXT end_conditional_rendering_ = nullptr;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  uint32_t timestamp_valid_bits_ = 0;
  std::unique_ptr<MemoryAllocator> memory_;
  VkCommandPool command_pool_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  VkPipelineCache pipeline_cache_ = VK_NULL_HANDLE;
  PFN_vkSetDebugUtilsObjectNameEXT set_object_name_ = nullptr;
};

}  // namespace skyglass::core
