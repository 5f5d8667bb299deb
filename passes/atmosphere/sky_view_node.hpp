#pragma once
// Sky-view node (fast sky path): the background radiance seen from the camera
// as a small 2D table over (azimuth from the sun, zenith angle), parameterized
// as shaders/atmosphere/sky_view.glsl says. Reads the precomputed LUTs (never
// changes them) and the atmospheric lighting uniforms (camera position, sun);
// writes the persistent "fast_sky.sky_view" image. A cached pass: the caller's
// key covers camera position, sun, size and the LUTs' keys, so an unchanged
// camera and sun add no work to the frame.
#include "engine/core/pipeline.hpp"
#include "passes/atmosphere/atmosphere_luts.hpp"

namespace skyglass::passes::atmosphere {

class SkyViewNode {
 public:
  explicit SkyViewNode(core::Context& ctx);
  /// `lighting` holds AtmosphericLightingUniforms; height must be even (one half per ray family).
  rg::ImageHandle add(rg::RenderGraph& graph, const LutHandles& luts, rg::BufferHandle lighting, VkSampler linear,
                      uint32_t width, uint32_t height, uint64_t cache_key) const;

 private:
  core::PipelineLayout layout_;
  core::Pipeline pipeline_;
};

}  // namespace skyglass::passes::atmosphere
