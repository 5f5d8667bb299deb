#pragma once
// How big the linked-list node pool is, frame after frame: plain arithmetic,
// tested without a GPU.
//   - Grow fast: when a frame asked for more nodes than the pool holds, the next
//     capacity is what it asked for plus 25 % headroom (capped by the budget), and
//     the frame is rendered again so that no fragment is lost.
//   - Shrink slowly: only after `shrink_after_frames` consecutive frames using
//     less than a quarter of the pool, to twice the largest of those frames' needs
//     (hysteresis: a scene that alternates between views does not reallocate
//     every frame).
#include <cstdint>

namespace skyglass::passes {

struct FragmentPoolDecision {
  uint64_t capacity = 0;  ///< nodes the pool should hold from now on
  bool rerender = false;  ///< the frame lost fragments that the new capacity holds
};

class FragmentPoolSizer {
 public:
  /// `max_nodes`: the budget (bytes / node size); `min_nodes` the floor of shrinking.
  FragmentPoolSizer(uint64_t initial_nodes, uint64_t max_nodes, uint64_t min_nodes = 4096,
                    uint32_t shrink_after_frames = 60);

  uint64_t capacity() const { return capacity_; }
  /// After a frame whose fragments asked for `requested` nodes.
  FragmentPoolDecision after_frame(uint64_t requested);

 private:
  uint64_t capacity_, max_nodes_, min_nodes_;
  uint32_t shrink_after_frames_;
  uint32_t low_frames_ = 0;
  uint64_t low_peak_ = 0;
};

}  // namespace skyglass::passes
