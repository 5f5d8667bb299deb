#pragma once
// Sky-view node (fast sky path): the background radiance seen from the camera
// as a small 2D table over (azimuth from the sun, zenith angle), parameterized
// as shaders/atmosphere/sky_view.glsl says. Reads the precomputed LUTs (never
// changes them) and the atmospheric lighting uniforms (camera position, sun);
// writes the persistent "fast_sky.sky_view" image. A cached pass: the caller's
// key covers camera position, sun, size and the LUTs' keys, so an unchanged
// camera and sun add no work to the frame. With a `condition` (a predicate from
// SkyVisibilityNode) the pass is conditional: its dispatch is discarded on the
// GPU when no pixel of the frame shows the background, the only pixels that
// read the table (docs/sky-skipping.md).
#include "engine/core/pipeline.hpp"
#include "passes/atmosphere/atmosphere_luts.hpp"

namespace skyglass::passes::atmosphere {

class SkyViewNode {
 public:
  static constexpr const char* k_pass_name = "fast_sky.sky_view";  ///< the pass's label (timings, dumps)
  /// The table, and the pass's cache id, across frames.
  static rg::PersistentId table_id() { return rg::PersistentId("fast_sky.sky_view"); }
  static rg::PersistentId cache_id() { return rg::PersistentId("fast_sky.sky_view"); }
  explicit SkyViewNode(core::Context& ctx);
  /// `lighting` holds AtmosphericLightingUniforms; height must be even (one half per ray family).
  /// A valid `condition` makes the pass conditional on it (PassBuilder::conditional_on).
  rg::ImageHandle add(rg::RenderGraph& graph, const LutHandles& luts, rg::BufferHandle lighting, VkSampler linear,
                      uint32_t width, uint32_t height, uint64_t cache_key, rg::BufferHandle condition = {}) const;

 private:
  core::PipelineLayout layout_;
  core::Pipeline pipeline_;
};

}  // namespace skyglass::passes::atmosphere
