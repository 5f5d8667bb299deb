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

namespace skyglass::passes {

class ListTransparency final : public TransparencyNode {
 public:
  /// `reference` selects the exact oracle (fp32 nodes, unbounded sort).
  ListTransparency(core::Context& ctx, bool reference, const TransparencySettings& settings);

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
  TransparencySettings settings_;
  TransparentGeometry geometry_;
  core::PipelineLayout resolve_layout_;
  core::Pipeline resolve_;
  std::unique_ptr<FragmentPoolSizer> sizer_;
  core::Buffer heads_, counters_, uniforms_, pool_, occupied_;
  uint64_t pool_capacity_ = 0;  ///< nodes the current pool holds (excluding the guard)
  uint32_t width_ = 0, height_ = 0;
};

}  // namespace skyglass::passes
