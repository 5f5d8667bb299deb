#include "engine/core/block_allocator.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace skyglass::core {

BlockAllocator::BlockAllocator(uint64_t capacity) : capacity_(capacity) {
  if (capacity > 0) free_.emplace(0, capacity);
}

std::optional<uint64_t> BlockAllocator::allocate(uint64_t size, uint64_t alignment) {
  if (size == 0) throw std::invalid_argument("BlockAllocator::allocate: size must be > 0");
  if (alignment == 0) alignment = 1;
  for (auto it = free_.begin(); it != free_.end(); ++it) {
    const uint64_t range_begin = it->first;
    const uint64_t range_end = it->first + it->second;
    const uint64_t remainder = range_begin % alignment;
    const uint64_t padding = remainder == 0 ? 0 : alignment - remainder;
    // Written as subtractions so huge sizes cannot overflow.
    if (padding > it->second || size > it->second - padding) continue;
    const uint64_t offset = range_begin + padding;
    const uint64_t end = offset + size;
    // Split: the padding before stays a free range, the tail after becomes one.
    if (padding > 0)
      it->second = padding;
    else
      free_.erase(it);
    if (end < range_end) free_.emplace(end, range_end - end);
    allocations_.emplace(offset, size);
    used_ += size;
    return offset;
  }
  return std::nullopt;
}

void BlockAllocator::free(uint64_t offset) {
  auto found = allocations_.find(offset);
  if (found == allocations_.end())
    throw std::invalid_argument("BlockAllocator::free: offset " + std::to_string(offset) +
                                " is not allocated (double free or foreign offset)");
  uint64_t begin = offset;
  uint64_t end = offset + found->second;
  used_ -= found->second;
  allocations_.erase(found);

  auto next = free_.lower_bound(begin);
  if (next != free_.end() && next->first == end) {  // merge the range after
    end += next->second;
    next = free_.erase(next);
  }
  if (next != free_.begin()) {  // merge the range before
    auto prev = std::prev(next);
    if (prev->first + prev->second == begin) {
      begin = prev->first;
      free_.erase(prev);
    }
  }
  free_.emplace(begin, end - begin);
}

uint64_t BlockAllocator::largest_free_range() const {
  uint64_t largest = 0;
  for (const auto& [offset, size] : free_) largest = std::max(largest, size);
  return largest;
}

}  // namespace skyglass::core
