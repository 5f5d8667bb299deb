#pragma once
// Aerial-perspective node (fast sky path): a camera-aligned froxel volume of
// in-scattering and per-channel transmittance between the camera and points
// along each froxel's view ray, out to the scene's extent (slices as
// shaders/atmosphere/aerial_perspective.glsl says). Reads the precomputed LUTs
// (never changes them), the camera and the atmospheric lighting uniforms
// (params.z = far distance); writes the persistent "fast_sky.aerial_inscatter"
// and "fast_sky.aerial_transmittance" images. Cached: the caller's key covers
// the camera, its projection, the sun, the far distance, the size and the LUTs.
#include "engine/core/pipeline.hpp"
#include "passes/atmosphere/atmosphere_luts.hpp"

#include <glm/glm.hpp>

namespace skyglass::passes::atmosphere {

class AerialPerspectiveNode {
 public:
  struct Volume {
    rg::ImageHandle inscatter, transmittance;
  };
  explicit AerialPerspectiveNode(core::Context& ctx);
  /// `camera` holds CameraUniforms, `lighting` AtmosphericLightingUniforms; size >= 2 on each axis.
  Volume add(rg::RenderGraph& graph, const LutHandles& luts, rg::BufferHandle camera, rg::BufferHandle lighting,
             VkSampler linear, glm::uvec3 size, uint64_t cache_key) const;

 private:
  core::PipelineLayout layout_;
  core::Pipeline pipeline_;
};

}  // namespace skyglass::passes::atmosphere
