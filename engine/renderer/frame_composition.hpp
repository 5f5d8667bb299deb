#pragma once
// A frame's render graph, composed by stateless functions that hand each other
// handles through a FrameBlackboard. Each function adds one stage, reads what
// earlier stages published and publishes what it made:
//
//   add_scene_inputs          -> SceneInputs
//   add_gbuffer               -> passes::GbufferOutputs
//   add_shadows               -> passes::ShadowHandles (a 1x1 stand-in without shadows)
//   add_lighting_environment  -> passes::LightingEnvironment (LUTs, fast-sky tables),
//                                AtmosphereTablePasses
//   add_opaque_lighting       -> passes::FrameImages
//   add_transparency          -> passes::FrameImages (composited)
//   add_lens_warp             -> passes::FrameImages (resampled)
//   add_exposure_and_tonemap  -> ToneMapped
//   add_readback
//
// The renderer owns the nodes (pipelines) and the resources (uniforms, scene
// buffers, readback); a FrameContext lends them to one composition. What a
// frame holds is decided by its FrameShape alone.
#include "engine/renderer/frame_blackboard.hpp"
#include "engine/renderer/frame_shape.hpp"
#include "engine/renderer/gpu_scene.hpp"
#include "passes/atmosphere/aerial_perspective_node.hpp"
#include "passes/atmosphere/atmosphere_luts.hpp"
#include "passes/atmosphere/sky_view_node.hpp"
#include "passes/atmosphere/sky_visibility_node.hpp"
#include "passes/atmospheric_lighting_node.hpp"
#include "passes/exposure_node.hpp"
#include "passes/gbuffer_node.hpp"
#include "passes/lens_warp_node.hpp"
#include "passes/plain_lighting_node.hpp"
#include "passes/readback_node.hpp"
#include "passes/shadow_map_node.hpp"
#include "passes/tonemap_node.hpp"
#include "passes/transparency/transparency.hpp"
#include "rendergraph/graph.hpp"

#include <glm/glm.hpp>

namespace skyglass::renderer {

/// The node objects a frame is built from (owned by the renderer).
struct FrameNodes {
  const passes::GbufferNode& gbuffer;
  const passes::PlainLightingNode& plain_lighting;
  const passes::AtmosphericLightingNode& atmospheric_lighting;
  const passes::atmosphere::AtmosphereLuts& luts;
  const passes::atmosphere::SkyVisibilityNode& sky_visibility;
  const passes::atmosphere::SkyViewNode& sky_view;
  const passes::atmosphere::AerialPerspectiveNode& aerial_perspective;
  passes::TransparencyNode* transparency;  ///< set when FrameShape::transparency
  const passes::LensWarpNode& lens_warp;
  const passes::ExposureNode& exposure;
  const passes::TonemapNode& tonemap;
  const passes::ReadbackNode& readback;
  const passes::ShadowMapNode& shadow_map;
};

/// The sun's shadow as a frame imports it (owned by the renderer).
struct ShadowResources {
  const core::Buffer& uniforms;            ///< ShadowUniforms of `cascades`
  const core::Image& stand_in;             ///< 1x1 D32 atlas for frames without shadows
  const passes::ShadowCascades& cascades;  ///< this frame's
  const passes::DrawList& casters;         ///< every opaque and MASK draw (not frustum-culled)
  VkSampler compare = VK_NULL_HANDLE, depth = VK_NULL_HANDLE;
  uint32_t resolution = 0;
};

/// The resources a frame imports (owned by the renderer, alive until it executed).
struct FrameResources {
  const core::Buffer& camera;                ///< CameraUniforms
  const core::Buffer& plain_lighting;        ///< PlainLightingUniforms
  const core::Buffer& atmospheric_lighting;  ///< AtmosphericLightingUniforms
  const GpuScene& scene;
  const passes::DrawList& opaque_draws;  ///< this frame's (frustum-culled) opaque and MASK draws
  const core::Buffer& lens_map;          ///< read when FrameShape::lens_warp
  const core::Buffer& readback_radiance;
  const core::Buffer& readback_distance;
  const core::Buffer& readback_ldr;
  glm::vec3 camera_position{0.0f};  ///< world metres
  ShadowResources shadow;
};

/// One composition's inputs: what the frame holds, and what it is built from.
struct FrameContext {
  FrameShape shape;
  FrameNodes nodes;
  FrameResources resources;
};

/// The imported scene and camera buffers.
struct SceneInputs {
  rg::BufferHandle camera, vertices, indices, materials;
};

/// The tonemapped output image.
struct ToneMapped {
  rg::ImageHandle ldr;
};

/// The passes of the atmosphere's table precomputation: indices [first, end) of
/// the graph's passes (empty without the atmosphere).
struct AtmosphereTablePasses {
  uint32_t first = 0, end = 0;
  bool contains(uint32_t pass) const { return pass >= first && pass < end; }
};

void add_scene_inputs(rg::RenderGraph& graph, FrameBlackboard& board, const FrameContext& frame);
void add_gbuffer(rg::RenderGraph& graph, FrameBlackboard& board, const FrameContext& frame);
void add_shadows(rg::RenderGraph& graph, FrameBlackboard& board, const FrameContext& frame);
void add_lighting_environment(rg::RenderGraph& graph, FrameBlackboard& board, const FrameContext& frame);
void add_opaque_lighting(rg::RenderGraph& graph, FrameBlackboard& board, const FrameContext& frame);
void add_transparency(rg::RenderGraph& graph, FrameBlackboard& board, const FrameContext& frame);
void add_lens_warp(rg::RenderGraph& graph, FrameBlackboard& board, const FrameContext& frame);
void add_exposure_and_tonemap(rg::RenderGraph& graph, FrameBlackboard& board, const FrameContext& frame);
void add_readback(rg::RenderGraph& graph, FrameBlackboard& board, const FrameContext& frame);

/// Every stage above, in order: the whole frame. Returns the blackboard, whose
/// entries say what the frame holds (e.g. which passes precompute tables).
FrameBlackboard compose_frame(rg::RenderGraph& graph, const FrameContext& frame);

}  // namespace skyglass::renderer
