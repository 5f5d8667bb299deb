#pragma once
// Per-pixel linked lists (A-buffer, Yang et al. 2010) and the exact reference
// built on the same lists.
//   list.clear    heads := end, counters := 0 (transfer fills)
//   list.insert   BLEND draws: one node per visible fragment (global atomic counter,
//                 atomic exchange of the pixel's head); nodes in a buffer-device-address
//                 pool, so the pool may exceed maxStorageBufferRange (128 MiB on lavapipe)
//   list.resolve  sort + composite over the lit opaque image, dispatched (indirect)
//                 over the pixels the insert pass listed as occupied
// LinkedList: 16-byte fp16 nodes, the K nearest kept sorted, the rest merged into
// a counted tail layer (transparent_list_resolve.frag). Reference: 32-byte fp32
// nodes, complete sort (transparent_reference_resolve.frag).
// Lossless overflow: fragments past the capacity write nothing but are counted;
// after the frame the pool grows (FragmentPoolSizer) and the renderer renders the
// frame again, so the final image has every fragment unless the budget is spent,
// in which case stats().lost says how many were dropped.
#include "engine/core/buffer.hpp"
#include "passes/transparency/fragment_pool_sizer.hpp"
#include "passes/transparency/transparent_geometry.hpp"

#include <memory>
#include <span>

namespace skyglass::passes {

/// The knobs of the linked list, or of the reference (`reference`: the last three
/// only, as it sorts every list completely):
///   list-depth               K, entries sorted per walk of a pixel's list: 8, 16 or 32
///   list-rounds              walks per pixel; lists of up to K x rounds fragments are sorted
///                            exactly, those behind merge into one counted tail layer
///   initial-nodes-per-pixel  pool size of the first frame (then FragmentPoolSizer follows the frames)
///   pool-budget-bytes        most memory the node pool may take; beyond it fragments are lost and counted
///   rerender-on-overflow     1: render a frame whose fragments overflowed the pool again into a grown pool
/// Figures (TransparencyStats::figures): "merged" (fragments in the tail layer),
/// "pool-nodes" (capacity), "pool-bytes", "pool-occupancy" (stored nodes / capacity).
std::span<const KnobSpec> list_knobs(bool reference);

struct ListSettings {
  uint32_t list_depth = 0;
  uint32_t list_rounds = 0;
  double initial_nodes_per_pixel = 0.0;
  uint64_t pool_budget_bytes = 0;
  bool rerender_on_overflow = false;

  /// The settings of resolved knob values (technique_registry.hpp resolve_knobs);
  /// the reference leaves list_depth and list_rounds 0.
  static ListSettings from(const KnobValues& knobs, bool reference);
};

class ListTransparency final : public TransparencyNode {
 public:
  /// `reference` selects the exact oracle (fp32 nodes, unbounded sort).
  ListTransparency(core::Context& ctx, bool reference, const ListSettings& settings);

  rg::ImageHandle add(rg::RenderGraph& graph, const TransparencyInputs& in) override;
  bool after_frame() override;
  std::string summary() const override;

  uint32_t node_bytes() const;
  /// Reads back the guard region after the pool's last node: true when no
  /// fragment was ever written past the capacity.
  bool guard_intact() const;

 private:
  void ensure_buffers(uint32_t width, uint32_t height);
  void allocate_pool(uint64_t capacity);

  core::Context& ctx_;
  bool reference_;
  ListSettings settings_;
  TransparentGeometry geometry_;
  core::PipelineLayout resolve_layout_;
  core::Pipeline resolve_;
  std::unique_ptr<FragmentPoolSizer> sizer_;
  core::Buffer heads_, counters_, uniforms_, pool_, occupied_;
  uint64_t pool_capacity_ = 0;  ///< nodes the current pool holds (excluding the guard)
  uint32_t width_ = 0, height_ = 0;
};

}  // namespace skyglass::passes
