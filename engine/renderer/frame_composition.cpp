#include "engine/renderer/frame_composition.hpp"

#include "rendergraph/executor/imports.hpp"

#include <stdexcept>

namespace skyglass::renderer {
namespace {

// Host-written uniforms: the queue submission makes host writes visible, so the
// graph only needs to know they arrive from the host.
constexpr rg::ResourceState k_host_written{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_WRITE_BIT,
                                           VK_IMAGE_LAYOUT_UNDEFINED};
// Scene and readback buffers were uploaded (or allocated) and waited for before the frame.
constexpr rg::ResourceState k_uploaded{VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED};
constexpr rg::ResourceState k_host_read{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT,
                                        VK_IMAGE_LAYOUT_UNDEFINED};
constexpr rg::ResourceState k_stand_in_state{VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                                             VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL};

}  // namespace

void add_scene_inputs(rg::RenderGraph& graph, FrameBlackboard& board, const FrameContext& frame) {
  const FrameResources& r = frame.resources;
  board.put(SceneInputs{rg::import_buffer(graph, r.camera, k_host_written),
                        rg::import_buffer(graph, r.scene.vertices(), k_uploaded),
                        rg::import_buffer(graph, r.scene.indices(), k_uploaded),
                        rg::import_buffer(graph, r.scene.materials(), k_uploaded)});
}

void add_gbuffer(rg::RenderGraph& graph, FrameBlackboard& board, const FrameContext& frame) {
  const SceneInputs& scene = board.get<SceneInputs>();
  passes::GbufferInputs in{scene.camera,
                           scene.vertices,
                           scene.indices,
                           scene.materials,
                           &frame.resources.opaque_draws,
                           frame.shape.render_size.x,
                           frame.shape.render_size.y};
  in.material_variants = frame.shape.material_variants;
  board.put(frame.nodes.gbuffer.add(graph, in));
}

void add_shadows(rg::RenderGraph& graph, FrameBlackboard& board, const FrameContext& frame) {
  const ShadowResources& r = frame.resources.shadow;
  passes::ShadowHandles shadow;
  shadow.uniforms = rg::import_buffer(graph, r.uniforms, k_host_written);
  shadow.compare = r.compare;
  shadow.depth = r.depth;
  if (frame.shape.shadows) {
    const SceneInputs& scene = board.get<SceneInputs>();
    shadow.map = frame.nodes.shadow_map.add(graph, {shadow.uniforms, scene.vertices, scene.indices, scene.materials,
                                                    &r.casters, &r.cascades, r.resolution});
  } else {
    // Uploaded once in the read layout; its uniforms say 0 cascades, so no lookup reads it.
    shadow.map = rg::import_image(graph, r.stand_in, k_stand_in_state);
  }
  board.put(shadow);
}

void add_lighting_environment(rg::RenderGraph& graph, FrameBlackboard& board, const FrameContext& frame) {
  const FrameShape& shape = frame.shape;
  const FrameNodes& nodes = frame.nodes;
  passes::LightingEnvironment env;
  env.shadow = board.get<passes::ShadowHandles>();
  if (shape.lighting != LightingMode::Atmosphere) {
    env.uniforms = rg::import_buffer(graph, frame.resources.plain_lighting, k_host_written);
    board.put(env);
    return;
  }
  env.atmosphere = true;
  env.uniforms = rg::import_buffer(graph, frame.resources.atmospheric_lighting, k_host_written);
  AtmosphereTablePasses tables{uint32_t(graph.passes().size()), 0};
  env.luts = nodes.luts.add(graph);
  tables.end = uint32_t(graph.passes().size());
  board.put(tables);
  env.lut_sampler = nodes.luts.sampler().handle();
  if (shape.fast_sky) {
    const SceneInputs& scene = board.get<SceneInputs>();
    const FastSkySettings& sizes = shape.fast_sky_tables;
    // Only background pixels read the sky view: with the classification in the
    // graph, its dispatch is discarded on the GPU when this frame has none.
    const rg::BufferHandle sky_condition =
        shape.classify_sky ? nodes.sky_visibility.add(graph, board.get<passes::GbufferOutputs>().depth,
                                                      shape.render_size.x, shape.render_size.y)
                           : rg::BufferHandle{};
    env.fast_sky.sky_view = nodes.sky_view.add(graph, env.luts, env.uniforms, env.lut_sampler, sizes.sky_view_width,
                                               sizes.sky_view_height, shape.sky_view_key, sky_condition);
    const auto volume = nodes.aerial_perspective.add(graph, env.luts, scene.camera, env.uniforms, env.lut_sampler,
                                                     sizes.froxels, shape.aerial_perspective_key);
    env.fast_sky.aerial_inscatter = volume.inscatter;
    env.fast_sky.aerial_transmittance = volume.transmittance;
  }
  board.put(env);
}

void add_opaque_lighting(rg::RenderGraph& graph, FrameBlackboard& board, const FrameContext& frame) {
  const FrameShape& shape = frame.shape;
  const passes::GbufferOutputs& gbuffer = board.get<passes::GbufferOutputs>();
  const passes::LightingEnvironment& env = board.get<passes::LightingEnvironment>();
  const rg::BufferHandle camera = board.get<SceneInputs>().camera;
  const glm::uvec2 size = shape.render_size;
  board.put(env.atmosphere ? frame.nodes.atmospheric_lighting.add(graph, gbuffer, camera, env, size.x, size.y,
                                                                  shape.split_lighting)
                           : frame.nodes.plain_lighting.add(graph, gbuffer, camera, env, size.x, size.y));
}

void add_transparency(rg::RenderGraph& graph, FrameBlackboard& board, const FrameContext& frame) {
  // Only a scene with BLEND draws gets a transparency technique in its graph.
  if (!frame.shape.transparency) return;
  if (!frame.nodes.transparency)
    throw std::logic_error("add_transparency: the frame has BLEND draws but no transparency technique");
  const SceneInputs& scene = board.get<SceneInputs>();
  passes::FrameImages lit = board.get<passes::FrameImages>();
  passes::TransparencyInputs in;
  in.camera = scene.camera;
  in.vertices = scene.vertices;
  in.indices = scene.indices;
  in.materials = scene.materials;
  in.lighting = board.get<passes::LightingEnvironment>();
  in.radiance = lit.radiance;
  in.depth = board.get<passes::GbufferOutputs>().depth;
  in.draws = &frame.resources.scene.blend_draws();
  in.camera_position = frame.resources.camera_position;
  in.width = frame.shape.render_size.x;
  in.height = frame.shape.render_size.y;
  lit.radiance = frame.nodes.transparency->add(graph, in);
  board.put(lit);
}

void add_lens_warp(rg::RenderGraph& graph, FrameBlackboard& board, const FrameContext& frame) {
  if (!frame.shape.lens_warp) return;
  const FrameShape& shape = frame.shape;
  const rg::BufferHandle map = rg::import_buffer(graph, frame.resources.lens_map, k_host_written);
  board.put(frame.nodes.lens_warp.add(graph, board.get<passes::FrameImages>(), map, shape.render_size.x,
                                      shape.render_size.y, shape.output_size.x, shape.output_size.y));
}

void add_exposure_and_tonemap(rg::RenderGraph& graph, FrameBlackboard& board, const FrameContext& frame) {
  const FrameShape& shape = frame.shape;
  const rg::ImageHandle radiance = board.get<passes::FrameImages>().radiance;
  const rg::BufferHandle exposure = frame.nodes.exposure.add(graph, radiance, shape.exposure);
  board.put(ToneMapped{frame.nodes.tonemap.add(graph, radiance, exposure, shape.exposure.channel_scale,
                                               shape.output_size.x, shape.output_size.y)});
}

void add_readback(rg::RenderGraph& graph, FrameBlackboard& board, const FrameContext& frame) {
  const FrameResources& r = frame.resources;
  const passes::FrameImages& lit = board.get<passes::FrameImages>();
  const rg::BufferHandle radiance = rg::import_buffer(graph, r.readback_radiance, k_uploaded, k_host_read);
  const rg::BufferHandle distance = rg::import_buffer(graph, r.readback_distance, k_uploaded, k_host_read);
  const rg::BufferHandle ldr = rg::import_buffer(graph, r.readback_ldr, k_uploaded, k_host_read);
  frame.nodes.readback.add(graph,
                           {{lit.radiance, radiance}, {lit.distance, distance}, {board.get<ToneMapped>().ldr, ldr}});
}

FrameBlackboard compose_frame(rg::RenderGraph& graph, const FrameContext& frame) {
  FrameBlackboard board;
  add_scene_inputs(graph, board, frame);
  add_gbuffer(graph, board, frame);
  add_shadows(graph, board, frame);
  add_lighting_environment(graph, board, frame);
  add_opaque_lighting(graph, board, frame);
  add_transparency(graph, board, frame);
  add_lens_warp(graph, board, frame);
  add_exposure_and_tonemap(graph, board, frame);
  add_readback(graph, board, frame);
  return board;
}

}  // namespace skyglass::renderer
