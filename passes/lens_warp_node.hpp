#pragma once
// Lens warp pass: the last step of a distorted camera. Reads the wide pinhole
// render (radiance RGBA32F, distance R32F) and a per-output-pixel map of source
// positions (a host-written storage buffer); writes the distorted image and its
// distance at the output size. It exists so lens models stay a CPU-side map:
// the renderer draws an ordinary pinhole view, and any model the host can invert
// (Brown-Conrady, Kannala-Brandt, ...) becomes one resampling pass.
#include "engine/core/pipeline.hpp"
#include "passes/plain_lighting_node.hpp"
#include "rendergraph/graph.hpp"

namespace skyglass::passes {

class LensWarpNode {
 public:
  explicit LensWarpNode(core::Context& ctx);
  /// `map`: width * height vec2 source pixel positions (pixel centres at
  /// integers; negative = outside the lens), row-major, top row first.
  FrameImages add(rg::RenderGraph& graph, const FrameImages& source, rg::BufferHandle map, uint32_t source_width,
                  uint32_t source_height, uint32_t width, uint32_t height) const;

 private:
  core::PipelineLayout layout_;
  core::Pipeline pipeline_;
};

}  // namespace skyglass::passes
