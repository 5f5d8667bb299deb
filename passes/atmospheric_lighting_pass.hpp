#pragma once
// Atmospheric deferred lighting pass (Bruneton & Neyret's equation 1 per pixel).
// Reads: the G-buffer, camera and lighting uniforms, and the atmosphere's LUTs
// (transmittance, scattering, single Mie, irradiance) with their uniforms.
// Writes: spectral HDR radiance (RGBA32F) and the distance to the camera (R32F),
// the same outputs as the plain DeferredLightingPass, so everything after it
// (tonemap, readback, transparency) is shared by both modes. Two pipelines: the
// full sky path evaluates the 4D tables per pixel; the fast one reads the
// per-frame sky-view LUT and froxel volume (FastSkyHandles) instead.
#include "engine/core/pipeline.hpp"
#include "engine/core/sampler.hpp"
#include "passes/atmosphere/atmosphere_luts.hpp"
#include "passes/atmosphere/fast_sky_handles.hpp"
#include "passes/deferred_lighting_pass.hpp"
#include "passes/gbuffer_pass.hpp"
#include "rendergraph/graph.hpp"

namespace skyglass::passes {

class AtmosphericLightingPass {
 public:
  explicit AtmosphericLightingPass(core::Context& ctx);
  /// `lighting` holds AtmosphericLightingUniforms; `lut_sampler` samples the LUTs
  /// (linear, clamp to edge). With valid `fast` handles the fast sky path runs.
  LightingOutputs add(rg::RenderGraph& graph, const GbufferOutputs& gbuffer, rg::BufferHandle camera,
                      rg::BufferHandle lighting, const atmosphere::LutHandles& luts, VkSampler lut_sampler,
                      uint32_t width, uint32_t height, const atmosphere::FastSkyHandles& fast = {}) const;

 private:
  core::PipelineLayout layout_, fast_layout_;
  core::Pipeline pipeline_, fast_pipeline_;
  core::Sampler nearest_;
};

}  // namespace skyglass::passes
