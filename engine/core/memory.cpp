#include "engine/core/memory.hpp"

#include "engine/core/object_counts.hpp"

#include <bit>
#include <cstdio>
#include <stdexcept>

namespace skyglass::core {

const char* to_string(MemoryUsage usage) {
  switch (usage) {
    case MemoryUsage::DeviceLocal: return "DeviceLocal";
    case MemoryUsage::Upload: return "Upload";
    case MemoryUsage::Readback: return "Readback";
  }
  return "?";
}

std::string format_bytes(uint64_t bytes) {
  char text[64];
  if (bytes < 1024) {
    std::snprintf(text, sizeof(text), "%llu B", static_cast<unsigned long long>(bytes));
  } else if (bytes < (1ull << 20)) {
    std::snprintf(text, sizeof(text), "%.1f KiB", static_cast<double>(bytes) / 1024.0);
  } else if (bytes < (1ull << 30)) {
    std::snprintf(text, sizeof(text), "%.1f MiB", static_cast<double>(bytes) / (1 << 20));
  } else {
    std::snprintf(text, sizeof(text), "%.2f GiB", static_cast<double>(bytes) / (1 << 30));
  }
  return text;
}

MemoryAllocator::MemoryAllocator(VkDevice device, VkPhysicalDevice physical_device,
                                 const VkPhysicalDeviceLimits& limits, bool device_address)
    : device_(device),
      max_allocation_count_(limits.maxMemoryAllocationCount),
      device_address_(device_address) {
  vkGetPhysicalDeviceMemoryProperties(physical_device, &properties_);
  // maxMemoryAllocationSize (Vulkan 1.1): beyond it vkAllocateMemory may fail or lie.
  VkPhysicalDeviceMaintenance3Properties maintenance3{};
  maintenance3.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES;
  VkPhysicalDeviceProperties2 properties2{};
  properties2.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2;
  properties2.pNext = &maintenance3;
  vkGetPhysicalDeviceProperties2(physical_device, &properties2);
  max_allocation_size_ = maintenance3.maxMemoryAllocationSize;
}

MemoryAllocator::~MemoryAllocator() {
  std::lock_guard lock(mutex_);
  for (auto& block : blocks_) {
    if (!block) continue;
    for (const auto& [offset, name] : block->names)
      std::fprintf(stderr, "[memory] leaked '%s' at offset %llu of a block\n", name.c_str(),
                   static_cast<unsigned long long>(offset));
    release(block->memory, block->mapped);
  }
  for (const auto& [memory, info] : dedicated_) {
    std::fprintf(stderr, "[memory] leaked '%s' (%s, dedicated)\n", info.name.c_str(),
                 format_bytes(info.size).c_str());
    vkFreeMemory(device_, memory, nullptr);
    count_destroyed(ObjectKind::DeviceMemory);
  }
}

uint32_t MemoryAllocator::choose_type(uint32_t type_bits, MemoryUsage usage, std::string_view what,
                                      VkDeviceSize size) const {
  // Host usages require coherent memory so nothing ever needs flush/invalidate.
  VkMemoryPropertyFlags required = 0, preferred = 0, avoided = 0;
  switch (usage) {
    case MemoryUsage::DeviceLocal:
      preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
      avoided = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;  // keep BAR memory for uploads
      break;
    case MemoryUsage::Upload:
      required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
      // Write-combined is fine for writes; small BAR heaps are kept for DeviceLocal spill.
      avoided = VK_MEMORY_PROPERTY_HOST_CACHED_BIT | VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
      break;
    case MemoryUsage::Readback:
      required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
      preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;  // uncached reads are very slow
      break;
  }
  int best_score = -1;
  uint32_t best = UINT32_MAX;
  for (uint32_t i = 0; i < properties_.memoryTypeCount; ++i) {
    if (!(type_bits & (1u << i))) continue;
    const VkMemoryPropertyFlags flags = properties_.memoryTypes[i].propertyFlags;
    if ((flags & required) != required) continue;
    if (flags & VK_MEMORY_PROPERTY_PROTECTED_BIT) continue;
    const int score = 4 * std::popcount(flags & preferred) + 2 - std::popcount(flags & avoided);
    if (score > best_score) {
      best_score = score;
      best = i;
    }
  }
  if (best == UINT32_MAX) {
    char bits[16];
    std::snprintf(bits, sizeof(bits), "0x%x", type_bits);
    throw VulkanError("no memory type for '" + std::string(what) + "' (" + format_bytes(size) +
                          ", " + to_string(usage) + ", allowed type bits " + bits + ")",
                      VK_ERROR_OUT_OF_DEVICE_MEMORY);
  }
  return best;
}

VkResult MemoryAllocator::allocate_memory(VkDeviceSize size, uint32_t type, VkDeviceMemory* memory,
                                          void** mapped) const {
  uint32_t live = static_cast<uint32_t>(dedicated_.size());
  for (const auto& block : blocks_) live += block ? 1 : 0;
  if (max_allocation_count_ != 0 && live >= max_allocation_count_)
    return VK_ERROR_TOO_MANY_OBJECTS;  // the driver may not report this itself
  VkMemoryAllocateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
  info.allocationSize = size;
  info.memoryTypeIndex = type;
  VkMemoryAllocateFlagsInfo flags{};
  flags.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO;
  if (device_address_) {
    // Any buffer in any block may ask vkGetBufferDeviceAddress.
    flags.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
    info.pNext = &flags;
  }
  VkResult r = vkAllocateMemory(device_, &info, nullptr, memory);
  if (r != VK_SUCCESS) return r;
  count_created(ObjectKind::DeviceMemory);
  *mapped = nullptr;
  // Persistent mapping: mapping is not free, and a block stays mapped for its lifetime.
  if (properties_.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) {
    r = vkMapMemory(device_, *memory, 0, VK_WHOLE_SIZE, 0, mapped);
    if (r != VK_SUCCESS) {
      vkFreeMemory(device_, *memory, nullptr);
      *memory = VK_NULL_HANDLE;
      count_destroyed(ObjectKind::DeviceMemory);
    }
  }
  return r;
}

void MemoryAllocator::release(VkDeviceMemory memory, void* mapped) const {
  if (mapped) vkUnmapMemory(device_, memory);
  vkFreeMemory(device_, memory, nullptr);
  count_destroyed(ObjectKind::DeviceMemory);
}

Allocation MemoryAllocator::allocate_dedicated(const VkMemoryRequirements& requirements,
                                               uint32_t type, MemoryUsage usage,
                                               std::string_view what) {
  if (max_allocation_size_ != 0 && requirements.size > max_allocation_size_)
    throw VulkanError("'" + std::string(what) + "' needs " + format_bytes(requirements.size) +
                          ", more than the device's maxMemoryAllocationSize (" +
                          format_bytes(max_allocation_size_) + "): lower the resolution",
                      VK_ERROR_OUT_OF_DEVICE_MEMORY);
  Allocation a;
  void* mapped = nullptr;
  const VkResult r = allocate_memory(requirements.size, type, &a.memory, &mapped);
  vk_check(r, "allocating " + format_bytes(requirements.size) + " (" + to_string(usage) +
                  ") for '" + std::string(what) + "'");
  a.size = requirements.size;
  a.memory_type = type;
  a.dedicated = true;
  a.mapped = usage == MemoryUsage::DeviceLocal ? nullptr : mapped;
  dedicated_.emplace(a.memory, Dedicated{a.size, std::string(what)});
  used_bytes_ += a.size;
  heap_used_[properties_.memoryTypes[type].heapIndex] += a.size;
  return a;
}

Allocation MemoryAllocator::allocate(const VkMemoryRequirements& requirements, MemoryUsage usage,
                                     bool linear, std::string_view what) {
  if (requirements.size == 0)
    throw std::invalid_argument("allocating memory for '" + std::string(what) + "': size is 0");
  std::lock_guard lock(mutex_);
  if (budget_ != 0 && used_bytes_ + requirements.size > budget_)
    throw OutOfBudget("allocating " + format_bytes(requirements.size) + " (" +
                      std::to_string(requirements.size) + " bytes) for '" + std::string(what) +
                      "' exceeds the memory budget: " + format_bytes(used_bytes_) + " of " +
                      format_bytes(budget_) + " in use; lower the resolution or the LUT sizes");
  const uint32_t type = choose_type(requirements.memoryTypeBits, usage, what, requirements.size);
  // The device's own limit: a heap holds what it reports and no more. Drivers
  // that over-commit (lavapipe allocates host memory) would otherwise fail
  // late, or take the whole machine's memory.
  const uint32_t heap = properties_.memoryTypes[type].heapIndex;
  const VkDeviceSize heap_size = properties_.memoryHeaps[heap].size;
  if (heap_used_[heap] + requirements.size > heap_size)
    throw OutOfBudget("allocating " + format_bytes(requirements.size) + " (" + std::to_string(requirements.size) +
                      " bytes) for '" + std::string(what) + "' exceeds device memory: heap " + std::to_string(heap) +
                      " holds " + format_bytes(heap_size) + " and " + format_bytes(heap_used_[heap]) +
                      " are in use; lower the resolution, the LUT sizes or the transparency pool budget");
  if (requirements.size > k_dedicated_threshold)
    return allocate_dedicated(requirements, type, usage, what);

  // First fit over the existing blocks of this type and kind.
  uint32_t index = UINT32_MAX;
  std::optional<uint64_t> offset;
  for (uint32_t i = 0; i < blocks_.size() && !offset; ++i) {
    Block* block = blocks_[i].get();
    if (!block || block->memory_type != type || block->linear != linear) continue;
    offset = block->ranges.allocate(requirements.size, requirements.alignment);
    if (offset) index = i;
  }
  if (!offset) {
    VkDeviceSize block_size = k_block_size;
    if (max_allocation_size_ != 0) block_size = std::min(block_size, max_allocation_size_);
    auto block = std::make_unique<Block>();
    if (allocate_memory(block_size, type, &block->memory, &block->mapped) != VK_SUCCESS) {
      // A full block may not fit where the resource itself still does.
      return allocate_dedicated(requirements, type, usage, what);
    }
    block->memory_type = type;
    block->linear = linear;
    block->ranges = BlockAllocator(block_size);
    offset = block->ranges.allocate(requirements.size, requirements.alignment);
    index = 0;
    while (index < blocks_.size() && blocks_[index]) ++index;
    if (index == blocks_.size()) blocks_.emplace_back();
    blocks_[index] = std::move(block);
  }
  Block& block = *blocks_[index];
  block.names.emplace(*offset, std::string(what));
  used_bytes_ += requirements.size;
  heap_used_[heap] += requirements.size;

  Allocation a;
  a.memory = block.memory;
  a.offset = *offset;
  a.size = requirements.size;
  a.memory_type = type;
  a.block = index;
  a.mapped = (usage != MemoryUsage::DeviceLocal && block.mapped)
                 ? static_cast<std::byte*>(block.mapped) + *offset
                 : nullptr;
  return a;
}

void MemoryAllocator::free(const Allocation& allocation) {
  if (!allocation.valid()) return;
  std::lock_guard lock(mutex_);
  if (allocation.dedicated) {
    auto it = dedicated_.find(allocation.memory);
    if (it == dedicated_.end())
      throw std::invalid_argument("MemoryAllocator::free: unknown dedicated allocation");
    used_bytes_ -= it->second.size;
    heap_used_[properties_.memoryTypes[allocation.memory_type].heapIndex] -= it->second.size;
    dedicated_.erase(it);
    vkFreeMemory(device_, allocation.memory, nullptr);  // unmaps implicitly
    count_destroyed(ObjectKind::DeviceMemory);
    return;
  }
  if (allocation.block >= blocks_.size() || !blocks_[allocation.block] ||
      blocks_[allocation.block]->memory != allocation.memory)
    throw std::invalid_argument("MemoryAllocator::free: allocation is not from this allocator");
  Block& block = *blocks_[allocation.block];
  block.ranges.free(allocation.offset);
  block.names.erase(allocation.offset);
  used_bytes_ -= allocation.size;
  heap_used_[properties_.memoryTypes[allocation.memory_type].heapIndex] -= allocation.size;
  if (block.ranges.empty()) {
    // Give empty blocks back at once: resolution changes should shrink the footprint.
    release(block.memory, block.mapped);
    blocks_[allocation.block].reset();
  }
}

MemoryAllocator::Stats MemoryAllocator::stats() const {
  std::lock_guard lock(mutex_);
  Stats s;
  for (const auto& block : blocks_) {
    if (!block) continue;
    ++s.block_count;
    s.reserved_bytes += block->ranges.capacity();
    s.allocation_count += static_cast<uint32_t>(block->ranges.allocation_count());
  }
  for (const auto& [memory, info] : dedicated_) {
    ++s.dedicated_count;
    ++s.allocation_count;
    s.reserved_bytes += info.size;
  }
  s.used_bytes = used_bytes_;
  return s;
}

void MemoryAllocator::set_budget(uint64_t bytes) {
  std::lock_guard lock(mutex_);
  budget_ = bytes;
}

uint64_t MemoryAllocator::budget() const {
  std::lock_guard lock(mutex_);
  return budget_;
}

}  // namespace skyglass::core
