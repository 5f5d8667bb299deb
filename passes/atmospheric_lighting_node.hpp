#pragma once
// Atmospheric deferred lighting pass (Bruneton & Neyret's equation 1 per pixel).
// Reads: the G-buffer, camera and lighting uniforms, and the atmosphere's LUTs
// (transmittance, scattering, single Mie, irradiance) with their uniforms.
// Writes: spectral HDR radiance (RGBA32F) and the distance to the camera (R32F),
// the same outputs as the plain PlainLightingNode, so everything after it
// (tonemap, readback, transparency) is shared by both modes. Two pipelines: the
// full sky path evaluates the 4D tables per pixel; the fast one reads the
// per-frame sky-view LUT and froxel volume (FastSkyHandles) instead. Each path
// runs as two draws by default: the G-buffer depth is bound read-only as the depth
// attachment (and sampled), a fragment depth of 1 passes LESS_OR_EQUAL only on
// background pixels and GREATER only on surfaces, and a draw's shader holds only
// its kind's code (but the full path's background draw; lavapipe skips the pixels a
// failed early depth test rejects, never a branch; docs/lighting-cost.md).
#include "engine/core/pipeline.hpp"
#include "engine/core/sampler.hpp"
#include "passes/gbuffer_node.hpp"
#include "passes/lighting_environment.hpp"
#include "passes/plain_lighting_node.hpp"
#include "rendergraph/graph.hpp"

namespace skyglass::passes {

class AtmosphericLightingNode {
 public:
  explicit AtmosphericLightingNode(core::Context& ctx);
  /// Lights the G-buffer from `environment` (which must hold the atmosphere); the
  /// fast sky path runs when it holds the fast-sky tables. `split_lighting` false
  /// draws every pixel with one shader (the same image).
  FrameImages add(rg::RenderGraph& graph, const GbufferOutputs& gbuffer, rg::BufferHandle camera,
                  const LightingEnvironment& environment, uint32_t width, uint32_t height,
                  bool split_lighting = true) const;

 private:
  /// One sky path's pipelines: every pixel in one draw, or background and surfaces apart.
  struct PathPipelines {
    core::Pipeline single, background, surfaces;
  };
  core::PipelineLayout layout_, fast_layout_;
  PathPipelines full_, fast_;
  core::Sampler nearest_;
};

}  // namespace skyglass::passes
