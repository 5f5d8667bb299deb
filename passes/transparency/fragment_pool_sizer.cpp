#include "passes/transparency/fragment_pool_sizer.hpp"

#include <algorithm>

namespace skyglass::passes {

FragmentPoolSizer::FragmentPoolSizer(uint64_t initial_nodes, uint64_t max_nodes, uint64_t min_nodes,
                                     uint32_t shrink_after_frames)
    : capacity_(std::clamp(initial_nodes, std::min(min_nodes, max_nodes), max_nodes)),
      max_nodes_(max_nodes),
      min_nodes_(std::min(min_nodes, max_nodes)),
      shrink_after_frames_(shrink_after_frames) {}

FragmentPoolDecision FragmentPoolSizer::after_frame(uint64_t requested) {
  if (requested > capacity_) {
    low_frames_ = 0;
    const uint64_t wanted = std::min(max_nodes_, requested + requested / 4);
    const bool grew = wanted > capacity_;
    capacity_ = std::max(capacity_, wanted);
    return {capacity_, grew};
  }
  if (requested < capacity_ / 4) {
    low_peak_ = low_frames_ == 0 ? requested : std::max(low_peak_, requested);
    if (++low_frames_ >= shrink_after_frames_) {
      capacity_ = std::clamp(2 * low_peak_, min_nodes_, capacity_);
      low_frames_ = 0;
    }
  } else {
    low_frames_ = 0;
  }
  return {capacity_, false};
}

}  // namespace skyglass::passes
