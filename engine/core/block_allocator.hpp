#pragma once
// Offset allocator for one VkDeviceMemory block, as pure logic (no Vulkan) so it is
// tested exhaustively on the CPU. Address-ordered first fit with alignment; free
// ranges are kept maximal by coalescing with both neighbours on free().
//
// bufferImageGranularity is not handled here: MemoryAllocator keeps linear
// resources (buffers) and optimal-tiling images in separate blocks, so two
// neighbours in one block are never of different kinds and the granularity
// (up to 64 KiB on some GPUs) never has to pad an allocation.
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>

namespace skyglass::core {

class BlockAllocator {
 public:
  explicit BlockAllocator(uint64_t capacity);

  /// Lowest offset that is a multiple of `alignment` (0 counts as 1) with `size` free
  /// bytes, or nullopt when no such range exists. Throws std::invalid_argument for size 0.
  std::optional<uint64_t> allocate(uint64_t size, uint64_t alignment);
  /// Returns the range allocated at `offset`. Throws std::invalid_argument on a double
  /// free or an offset that allocate() never returned.
  void free(uint64_t offset);

  uint64_t capacity() const { return capacity_; }
  /// Sum of the sizes asked for by live allocations (alignment padding stays free).
  uint64_t used() const { return used_; }
  uint64_t largest_free_range() const;
  size_t allocation_count() const { return allocations_.size(); }
  bool empty() const { return allocations_.empty(); }

 private:
  uint64_t capacity_;
  uint64_t used_ = 0;
  std::map<uint64_t, uint64_t> free_;         // offset -> size, maximal, non-adjacent
  std::map<uint64_t, uint64_t> allocations_;  // offset -> size
};

}  // namespace skyglass::core
