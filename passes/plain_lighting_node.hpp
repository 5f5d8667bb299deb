#pragma once
// Plain deferred lighting pass: one directional sun plus a constant ambient term.
// Reads: the G-buffer, the camera and the lighting environment's uniforms. Writes: linear HDR radiance
// (RGBA32F) and the per-pixel distance to the camera in metres (R32F, +inf for
// sky), which becomes the EXR's Z channel. This mode stays as the baseline the
// atmospheric lighting's cost is measured against.
#include "engine/core/pipeline.hpp"
#include "engine/core/sampler.hpp"
#include "passes/frame_images.hpp"
#include "passes/gbuffer_node.hpp"
#include "passes/lighting_environment.hpp"
#include "rendergraph/graph.hpp"

namespace skyglass::passes {

class PlainLightingNode {
 public:
  explicit PlainLightingNode(core::Context& ctx);
  /// `environment` is a plain one (its uniforms are PlainLightingUniforms).
  FrameImages add(rg::RenderGraph& graph, const GbufferOutputs& gbuffer, rg::BufferHandle camera,
                  const LightingEnvironment& environment, uint32_t width, uint32_t height) const;

 private:
  core::PipelineLayout layout_;
  core::Pipeline pipeline_;
  core::Sampler nearest_;
};

}  // namespace skyglass::passes
