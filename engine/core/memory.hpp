#pragma once
// Device memory: 64 MiB blocks per (memory type, linear/optimal) sub-allocated with
// BlockAllocator, dedicated VkDeviceMemory for big resources, persistent mapping for
// host-visible types, and an optional byte budget that fails with the resource's name.
#include <vulkan/vulkan_core.h>

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "engine/core/block_allocator.hpp"
#include "engine/core/errors.hpp"

namespace skyglass::core {

enum class MemoryUsage {
  DeviceLocal,  ///< GPU-only; never mapped (even where the type happens to be host-visible)
  Upload,       ///< HOST_VISIBLE | HOST_COHERENT, persistently mapped (staging, constants)
  Readback,     ///< HOST_VISIBLE | HOST_COHERENT, HOST_CACHED preferred, persistently mapped
};

const char* to_string(MemoryUsage usage);

/// A range of device memory. `mapped` is non-null for Upload and Readback.
struct Allocation {
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize offset = 0, size = 0;
  void* mapped = nullptr;
  uint32_t memory_type = 0;
  uint32_t block = UINT32_MAX;  ///< index of the owning block; UINT32_MAX when dedicated
  bool dedicated = false;
  bool valid() const { return memory != VK_NULL_HANDLE; }
};

/// Thrown when an allocation would exceed MemoryAllocator::set_budget().
class OutOfBudget : public VulkanError {
 public:
  explicit OutOfBudget(const std::string& message)
      : VulkanError(message, VK_ERROR_OUT_OF_DEVICE_MEMORY) {}
};

/// Thread-safe. Every allocate() must be matched by free() before destruction; leaks are
/// listed by name on stderr when the allocator is destroyed.
class MemoryAllocator {
 public:
  static constexpr VkDeviceSize k_block_size = 64ull << 20;
  /// Larger requests get their own VkDeviceMemory: packing them would waste most of a block.
  static constexpr VkDeviceSize k_dedicated_threshold = k_block_size / 2;

  /// `device_address`: allocate with VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT (set when the
  /// bufferDeviceAddress feature is enabled, so any buffer may use SHADER_DEVICE_ADDRESS).
  MemoryAllocator(VkDevice device, VkPhysicalDevice physical_device,
                  const VkPhysicalDeviceLimits& limits, bool device_address = false);
  ~MemoryAllocator();
  MemoryAllocator(const MemoryAllocator&) = delete;
  MemoryAllocator& operator=(const MemoryAllocator&) = delete;

  /// `linear`: true for buffers (and linear-tiling images), false for optimal images.
  /// `what` names the resource in errors and leak reports.
  Allocation allocate(const VkMemoryRequirements& requirements, MemoryUsage usage, bool linear,
                      std::string_view what);
  /// No-op for an invalid Allocation; std::invalid_argument for one this allocator never made.
  void free(const Allocation& allocation);

  struct Stats {
    uint64_t reserved_bytes = 0;  ///< VkDeviceMemory held: blocks + dedicated
    uint64_t used_bytes = 0;      ///< bytes handed to resources (requirement sizes)
    uint32_t block_count = 0, dedicated_count = 0, allocation_count = 0;
  };
  Stats stats() const;

  /// Cap on used_bytes (0 = no cap). Counts what resources ask for, not block
  /// reservations, so it does not depend on the block size.
  void set_budget(uint64_t bytes);
  uint64_t budget() const;

  const VkPhysicalDeviceMemoryProperties& properties() const { return properties_; }

 private:
  struct Block {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    void* mapped = nullptr;
    uint32_t memory_type = 0;
    bool linear = true;
    BlockAllocator ranges{0};
    std::map<VkDeviceSize, std::string> names;  // offset -> resource, for leak reports
  };
  struct Dedicated {
    VkDeviceSize size = 0;
    std::string name;
  };

  uint32_t choose_type(uint32_t type_bits, MemoryUsage usage, std::string_view what,
                       VkDeviceSize size) const;
  VkResult allocate_memory(VkDeviceSize size, uint32_t type, VkDeviceMemory* memory,
                           void** mapped) const;
  Allocation allocate_dedicated(const VkMemoryRequirements& requirements, uint32_t type,
                                MemoryUsage usage, std::string_view what);
  void release(VkDeviceMemory memory, void* mapped) const;

  VkDevice device_;
  VkPhysicalDeviceMemoryProperties properties_{};
  VkDeviceSize max_allocation_size_ = 0;
  uint32_t max_allocation_count_ = 0;  // maxMemoryAllocationCount: as low as 4096 on Windows
  bool device_address_ = false;

  mutable std::mutex mutex_;
  std::vector<std::unique_ptr<Block>> blocks_;  // null slots are reused
  std::unordered_map<VkDeviceMemory, Dedicated> dedicated_;
  uint64_t used_bytes_ = 0;
  uint64_t budget_ = 0;
  std::array<uint64_t, VK_MAX_MEMORY_HEAPS> heap_used_{};  // requirement sizes per heap
};

/// "1.5 MiB", "64.0 MiB", "512 B": sizes in error messages.
std::string format_bytes(uint64_t bytes);

}  // namespace skyglass::core
