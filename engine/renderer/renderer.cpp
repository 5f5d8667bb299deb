#include "engine/renderer/renderer.hpp"

#include "engine/renderer/draw_culling.hpp"
#include "engine/renderer/frame_composition.hpp"

#include "engine/atmosphere/gpu_uniforms.hpp"
#include "engine/core/context.hpp"
#include "engine/core/transfer.hpp"
#include "passes/atmosphere/frame_blocks.hpp"
#include "passes/transparency/technique_registry.hpp"
#include "rendergraph/executor/imports.hpp"
#include "shaders/shared/gpu_types.hpp"
#include "shaders/shared/lighting_types.hpp"

#include <algorithm>
#include <cmath>

#include <cstring>
#include <span>
#include <stdexcept>

namespace skyglass::renderer {
namespace {

// The camera of `c` as the shadow cascades need it: the image corners' rays
// from its clip-to-world-offset matrix (any projection: off-centre, wide).
passes::ShadowCamera shadow_camera(const gpu::CameraUniforms& c) {
  passes::ShadowCamera s;
  s.position = glm::vec3(c.position);
  s.forward = -glm::normalize(glm::vec3(c.view[0][2], c.view[1][2], c.view[2][2]));
  const glm::vec2 corners[4] = {{-1.0f, -1.0f}, {1.0f, -1.0f}, {-1.0f, 1.0f}, {1.0f, 1.0f}};
  for (int k = 0; k < 4; ++k) {
    const glm::vec4 h = c.inverse_view_projection_from_camera * glm::vec4(corners[k], 0.5f, 1.0f);
    const glm::vec3 ray = glm::vec3(h) / h.w;
    s.corner_rays[k] = ray / glm::dot(ray, s.forward);
  }
  return s;
}

// The camera a graph dump assumes (it has no view): at the scene's centre, level,
// looking down -Z with a 60 degree square view.
passes::ShadowCamera overview_shadow_camera(const scene::Aabb& bounds) {
  passes::ShadowCamera s;
  s.position = bounds.center();
  s.forward = glm::vec3(0.0f, 0.0f, -1.0f);
  const float t = std::tan(glm::radians(30.0f));
  const glm::vec2 corners[4] = {{-t, -t}, {t, -t}, {-t, t}, {t, t}};
  for (int k = 0; k < 4; ++k) s.corner_rays[k] = glm::vec3(corners[k], -1.0f);
  return s;
}

}  // namespace

Renderer::Renderer(core::Context& ctx)
    : ctx_(ctx),
      gbuffer_(ctx),
      lighting_(ctx),
      atmospheric_lighting_(ctx),
      exposure_(ctx),
      tonemap_(ctx),
      lens_warp_(ctx),
      luts_(ctx),
      sky_view_(ctx),
      aerial_perspective_(ctx),
      sky_visibility_(ctx),
      executor_(ctx),
      camera_ubo_(ctx, sizeof(gpu::CameraUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, core::MemoryUsage::Upload,
                  "camera"),
      lighting_ubo_(ctx, sizeof(gpu::PlainLightingUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                    core::MemoryUsage::Upload, "lighting"),
      atmospheric_lighting_ubo_(ctx, sizeof(gpu::AtmosphericLightingUniforms),
                                VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | passes::k_atmosphere_frame_block_usage,
                                core::MemoryUsage::Upload, "atmospheric_lighting"),
      shadow_map_(ctx),
      shadow_ubo_(ctx, sizeof(gpu::ShadowUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, core::MemoryUsage::Upload,
                  "shadow"),
      no_shadow_map_(
          ctx, core::ImageCreateInfo{1, 1, 1, 1, 1, passes::ShadowMapNode::k_format,
                                     VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, "shadow.none"}),
      shadow_compare_(core::Sampler::comparison(ctx, VK_FILTER_LINEAR)),
      shadow_depth_(ctx, VK_FILTER_NEAREST, VK_FILTER_NEAREST, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                    VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                    VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, 0.0f) {
  if (ctx.has_device()) {
    const float far = 1.0f;
    core::upload_image(ctx, no_shadow_map_, std::as_bytes(std::span(&far, 1)), VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL,
                       false);
  }
}

passes::ShadowCascades Renderer::prepare_shadows(const FrameSettings& s, const passes::ShadowCamera& camera) {
  const float tan_sun = float(std::tan(s.atmosphere.sun_angular_radius));
  const passes::ShadowCascades cascades = passes::fit_cascades(
      s.shadows, camera, glm::normalize(s.sun_direction), scene_ ? scene_->caster_bounds() : scene::Aabb{}, tan_sun);
  std::memcpy(shadow_ubo_.mapped(), &cascades.uniforms, sizeof(cascades.uniforms));
  return cascades;
}

void Renderer::configure_atmosphere(const FrameSettings& s) {
  // Re-upload only when something the tables depend on changed: the cached LUT
  // nodes then see unchanged keys and stay out of the frame.
  const atmosphere::CacheKeys keys = atmosphere::cache_keys(s.atmosphere, s.luts);
  if (luts_configured_ && keys == luts_keys_) return;
  luts_.configure(s.atmosphere, s.luts);
  luts_keys_ = keys;
  luts_configured_ = true;
}

void Renderer::set_lut_cache(const passes::atmosphere::LutCacheOptions& options) {
  lut_cache_.reset();
  if (!options.directory.empty()) lut_cache_ = std::make_unique<passes::atmosphere::LutCache>(ctx_, options);
}

void Renderer::load_scene(const scene::Scene& scene, const TextureFiltering& filtering) {
  scene_.reset();  // free the old scene's memory before uploading the new one
  scene_ = std::make_unique<GpuScene>(ctx_, scene, filtering);
  scene_bounds_ = scene.bounds;
}

float Renderer::texture_anisotropy() const {
  return scene_ ? scene_->max_anisotropy() : 0.0f;
}

bool Renderer::prepare_fast_sky(const scene::ViewSetup& view, const FrameSettings& s,
                                gpu::AtmosphericLightingUniforms& u, uint64_t& sky_view_key,
                                uint64_t& aerial_perspective_key) const {
  u.params.z = 0.0f;
  if (s.lighting != LightingMode::Atmosphere || s.sky_path != SkyPath::Fast) return false;
  // Above the top of the atmosphere the camera-centred tables would have to be
  // re-centred on each ray's entry point: the full path handles that per pixel.
  const double r_km = double(glm::length(glm::vec3(u.camera_km)));
  if (r_km >= s.atmosphere.top_radius_m / 1000.0) return false;
  // The froxels reach the farthest corner of the scene (or the far plane): a
  // street scene ends within a few km, so 32 slices stay dense where it is.
  double far_m = 1.0;
  if (!scene_bounds_.empty())
    for (int i = 0; i < 8; ++i) {
      const glm::vec3 corner((i & 1) ? scene_bounds_.max.x : scene_bounds_.min.x,
                             (i & 2) ? scene_bounds_.max.y : scene_bounds_.min.y,
                             (i & 4) ? scene_bounds_.max.z : scene_bounds_.min.z);
      far_m = std::max(far_m, double(glm::length(corner - view.position)));
    }
  if (view.zfar > 0.0f && std::isfinite(view.zfar)) far_m = std::min(far_m, double(view.zfar));
  far_m = std::max(far_m * 1.01, 1.0);  // margin: the farthest point must not fall past the last slice
  u.params.z = float(far_m);

  const FastSkySettings& f = s.fast_sky;
  const atmosphere::CacheKeys& k = luts_.keys();
  atmosphere::Hasher common;
  common.add(k.transmittance).add(k.direct_irradiance).add(k.single_scattering).add(k.multiple_base);
  common.add(uint64_t(luts_.adaptive_orders()));  // an adaptive precompute's order count changes the tables
  for (int c = 0; c < 4; ++c) common.add(double(u.sun_direction[c]));
  // The sky view depends on the camera's position only, not where it looks. The
  // position is keyed to 1 cm: turning a camera moves its reconstructed position
  // by float rounding, which must not rebuild the table.
  atmosphere::Hasher sky(common);
  for (int c = 0; c < 3; ++c) sky.add(uint64_t(std::llround(double(u.camera_km[c]) * 1e5)));
  sky_view_key = sky.add(uint64_t(f.sky_view_width)).add(uint64_t(f.sky_view_height)).value();
  atmosphere::Hasher froxel(common);
  for (int c = 0; c < 4; ++c) froxel.add(double(u.camera_km[c]));
  const glm::mat4 inverse_vp = glm::inverse(view.projection * view.view);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) froxel.add(double(inverse_vp[c][r]));
  for (int c = 0; c < 3; ++c) froxel.add(double(view.position[c]));
  froxel.add(far_m).add(uint64_t(f.froxels.x)).add(uint64_t(f.froxels.y)).add(uint64_t(f.froxels.z));
  aerial_perspective_key = froxel.value();
  return true;
}

void Renderer::ensure_readback(uint32_t width, uint32_t height) {
  if (width == readback_width_ && height == readback_height_) return;
  const VkDeviceSize pixels = VkDeviceSize(width) * height;
  readback_radiance_ = core::Buffer(ctx_, pixels * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT, core::MemoryUsage::Readback,
                                    "readback.radiance");
  readback_distance_ = core::Buffer(ctx_, pixels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, core::MemoryUsage::Readback,
                                    "readback.distance");
  readback_ldr_ =
      core::Buffer(ctx_, pixels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, core::MemoryUsage::Readback, "readback.ldr");
  readback_width_ = width;
  readback_height_ = height;
}

rg::CompiledGraph Renderer::compile(const rg::RenderGraph& graph) {
  rg::CompileResult result = rg::compile(graph, executor_.compile_context(graph));
  if (!result.ok()) throw std::logic_error("frame graph does not compile:\n" + result.error_text());
  return std::move(*result.graph);
}

void Renderer::ensure_lens_map(const FrameSettings& s) {
  if (!s.lens_warp) return;
  const auto& map = s.lens_warp->map;
  if (!map || map->size() != size_t(s.width) * s.height)
    throw std::invalid_argument("FrameSettings::lens_warp.map must hold width * height source positions");
  if (s.lens_warp->source_width == 0 || s.lens_warp->source_height == 0)
    throw std::invalid_argument("FrameSettings::lens_warp source size must be at least 1x1");
  if (map.get() == lens_map_source_) return;
  const VkDeviceSize bytes = map->size() * sizeof(glm::vec2);
  if (lens_map_.size() != bytes)
    lens_map_ = core::Buffer(ctx_, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, core::MemoryUsage::Upload, "lens_map");
  std::memcpy(lens_map_.mapped(), map->data(), bytes);
  lens_map_source_ = map.get();
  lens_map_keep_ = map;  // keeps the pointer's identity valid as the cache key
}

void Renderer::ensure_transparency(const passes::TransparencySettings& t) {
  if (transparency_ && t == transparency_settings_) return;
  transparency_.reset();  // free the old technique's memory first
  transparency_ = passes::make_transparency(ctx_, t);
  transparency_settings_ = t;
}

FrameContext Renderer::frame_context(const FrameShape& shape, const passes::DrawList& opaque_draws,
                                     const glm::vec3& camera_position, const passes::ShadowCascades& cascades,
                                     const FrameSettings& settings) const {
  const FrameNodes nodes{gbuffer_,
                         lighting_,
                         atmospheric_lighting_,
                         luts_,
                         sky_visibility_,
                         sky_view_,
                         aerial_perspective_,
                         shape.transparency ? transparency_.get() : nullptr,
                         lens_warp_,
                         exposure_,
                         tonemap_,
                         readback_,
                         shadow_map_};
  const ShadowResources shadow{shadow_ubo_,
                               no_shadow_map_,
                               cascades,
                               scene_->opaque_draws(),
                               shadow_compare_.handle(),
                               shadow_depth_.handle(),
                               settings.shadows.resolution};
  const FrameResources resources{
      camera_ubo_, lighting_ubo_,      atmospheric_lighting_ubo_, *scene_,       opaque_draws,
      lens_map_,   readback_radiance_, readback_distance_,        readback_ldr_, camera_position,
      shadow};
  return FrameContext{shape, nodes, resources};
}

Frame Renderer::render(const scene::ViewSetup& view, const FrameSettings& s) {
  if (!scene_) throw std::logic_error("Renderer::render called before load_scene");
  if (s.width == 0 || s.height == 0) throw std::invalid_argument("frame size must be at least 1x1");
  ensure_readback(s.width, s.height);
  ensure_lens_map(s);
  const glm::uvec2 size = render_size(s);

  gpu::CameraUniforms camera{};
  camera.view = view.view;
  camera.projection = view.projection;
  camera.view_projection = view.projection * view.view;
  camera.inverse_view_projection = glm::inverse(camera.view_projection);
  glm::dmat4 view_rotation(view.view);
  view_rotation[3] = glm::dvec4(0.0, 0.0, 0.0, 1.0);
  camera.inverse_view_projection_from_camera = glm::mat4(glm::inverse(glm::dmat4(view.projection) * view_rotation));
  camera.position = glm::vec4(view.position, 1.0f);
  camera.viewport = glm::vec4(float(size.x), float(size.y), 1.0f / float(size.x), 1.0f / float(size.y));
  std::memcpy(camera_ubo_.mapped(), &camera, sizeof(camera));

  gpu::PlainLightingUniforms lighting{};
  lighting.sun_direction = glm::vec4(glm::normalize(s.sun_direction), 0.0f);
  lighting.sun_illuminance = glm::vec4(s.sun_illuminance, 0.0f);
  lighting.ambient = glm::vec4(s.ambient, 0.0f);
  lighting.sky_color = glm::vec4(s.sky_color, 0.0f);
  std::memcpy(lighting_ubo_.mapped(), &lighting, sizeof(lighting));

  bool fast_sky = false;
  float fast_sky_far_m = 0.0f;
  uint64_t sky_view_key = 0, aerial_perspective_key = 0;
  if (s.lighting == LightingMode::Atmosphere) {
    configure_atmosphere(s);
    gpu::AtmosphericLightingUniforms atmo{};
    atmo.sun_direction =
        glm::vec4(glm::normalize(s.sun_direction), float(std::cos(s.atmosphere.sun_angular_radius)));
    // The planet centre lies below world (0, 0): the camera's planet-centred
    // position in km, its altitude in metres.
    const double altitude_m = double(view.position.y) + s.altitude_offset_m;
    const double bottom_km = s.atmosphere.bottom_radius_m / 1000.0;
    atmo.camera_km = glm::vec4(view.position.x / 1000.0f, float(bottom_km + altitude_m / 1000.0),
                               view.position.z / 1000.0f, float(altitude_m));
    atmo.params = glm::vec4(s.sun_disc ? 1.0f : 0.0f, 1.0f, 0.0f, 0.0f);
    fast_sky = prepare_fast_sky(view, s, atmo, sky_view_key, aerial_perspective_key);
    fast_sky_far_m = atmo.params.z;
    std::memcpy(atmospheric_lighting_ubo_.mapped(), &atmo, sizeof(atmo));
  }

  // Culled: the draws inside the frustum; unculled: the scene's own list, not a copy.
  passes::DrawList culled_draws;
  if (s.frustum_culling) cull_to_frustum(scene_->opaque_draws(), view, culled_draws);
  const passes::DrawList& opaque_draws = s.frustum_culling ? culled_draws : scene_->opaque_draws();
  const SkyClassificationFacts sky_facts{
      ctx_.features().conditional_rendering, previous_frame_saw_sky_,
      executor_.pool().cache_key(passes::atmosphere::SkyViewNode::cache_id()) != sky_view_key};
  const bool has_blend = !scene_->blend_draws().items.empty();
  FrameShape shape = frame_shape(s, fast_sky, sky_facts, has_blend, sky_view_key, aerial_perspective_key);
  const passes::ShadowCascades cascades = prepare_shadows(s, shadow_camera(camera));
  shape.shadows = cascades.drawn_count() > 0;
  Frame frame;
  frame.sky_classified = shape.classify_sky;
  frame.opaque_draws = uint32_t(scene_->opaque_draws().items.size());
  frame.opaque_draws_drawn = uint32_t(opaque_draws.items.size());
  frame.fast_sky = shape.fast_sky;
  frame.fast_sky_far_m = shape.fast_sky ? fast_sky_far_m : 0.0f;
  frame.has_transparency = shape.transparency;
  frame.shadow_cascades = cascades.drawn_count();
  if (frame.has_transparency) {
    ensure_transparency(s.transparency);
    transparency_->begin_frame();
  }
  const FrameContext context = frame_context(shape, opaque_draws, view.position, cascades, s);
  // A linked-list frame whose fragments overflowed the pool is rendered again
  // into the grown pool (same inputs, so the same image with every fragment).
  for (uint32_t attempt = 0;; ++attempt) {
    rg::RenderGraph graph;
    const FrameBlackboard board = compose_frame(graph, context);
    const bool cached_luts = lut_cache_ && s.lighting == LightingMode::Atmosphere;
    if (cached_luts) {
      const std::vector<std::string> restored =
          lut_cache_->restore(luts_, graph, executor_.pool(), luts_.resolved_orders());
      frame.lut_stages_restored.insert(frame.lut_stages_restored.end(), restored.begin(), restored.end());
    }
    const rg::CompiledGraph compiled = compile(graph);
    if (shape.classify_sky) sky_visibility_.begin_frame();
    frame.stats = executor_.execute(graph, compiled, rg::ExecuteOptions{s.time_each_pass});
    if (const AtmosphereTablePasses* tables = board.find<AtmosphereTablePasses>())
      for (const rg::CompiledPass& p : compiled.order) frame.atmosphere_tables_computed |= tables->contains(p.pass);
    if (cached_luts) {
      const std::vector<std::string> stored = lut_cache_->store(luts_, graph, executor_.pool(), luts_.resolved_orders());
      frame.lut_stages_stored.insert(frame.lut_stages_stored.end(), stored.begin(), stored.end());
    }
    if (!frame.has_transparency || !transparency_->after_frame() || attempt >= 3) break;
  }
  if (frame.has_transparency) {
    frame.transparency = transparency_->stats();
    frame.transparency.summary = transparency_->summary();
  }
  frame.width = s.width;
  frame.height = s.height;
  frame.radiance_units = s.lighting == LightingMode::Atmosphere ? "W m^-2 sr^-1 nm^-1" : "relative";
  frame.wavelengths_nm = s.lighting == LightingMode::Atmosphere ? "680 550 440" : "";
  const size_t pixels = size_t(s.width) * s.height;
  frame.radiance.resize(pixels * 4);
  frame.distance.resize(pixels);
  frame.ldr.resize(pixels * 4);
  std::memcpy(frame.radiance.data(), readback_radiance_.mapped(), pixels * 16);
  std::memcpy(frame.distance.data(), readback_distance_.mapped(), pixels * 4);
  std::memcpy(frame.ldr.data(), readback_ldr_.mapped(), pixels * 4);
  if (shape.fast_sky)
    previous_frame_saw_sky_ = shape.classify_sky ? sky_visibility_.sky_visible()
                                                 : std::any_of(frame.distance.begin(), frame.distance.end(),
                                                               [](float d) { return std::isinf(d); });
  return frame;
}

std::string Renderer::graph_dot(const FrameSettings& settings) {
  rg::RenderGraph graph;
  return first_frame_graph(settings, graph).to_dot(graph);
}

rg::CompiledGraph Renderer::first_frame_graph(const FrameSettings& settings, rg::RenderGraph& graph) {
  if (!scene_) throw std::logic_error("Renderer::first_frame_graph called before load_scene");
  ensure_readback(settings.width, settings.height);
  ensure_lens_map(settings);
  if (settings.lighting == LightingMode::Atmosphere) configure_atmosphere(settings);
  // The dump shows the fast path's nodes for a camera inside the atmosphere, every
  // opaque draw (no view to cull with), and the sky view conditional on the
  // classification wherever a first frame with a new table would classify.
  const bool fast_sky = settings.lighting == LightingMode::Atmosphere && settings.sky_path == SkyPath::Fast;
  const SkyClassificationFacts first_frame{ctx_.features().conditional_rendering, false, true};
  const bool has_blend = !scene_->blend_draws().items.empty();
  FrameShape shape = frame_shape(settings, fast_sky, first_frame, has_blend);
  if (has_blend) ensure_transparency(settings.transparency);
  // The dump's camera: at the scene's centre, level, looking down -Z with a 60 degree view.
  const passes::ShadowCamera camera = overview_shadow_camera(scene_bounds_);
  const passes::ShadowCascades cascades = prepare_shadows(settings, camera);
  shape.shadows = cascades.drawn_count() > 0;
  compose_frame(graph, frame_context(shape, scene_->opaque_draws(), camera.position, cascades, settings));
  // Tables on disk count as computed: the dump shows their passes skipped.
  if (lut_cache_ && settings.lighting == LightingMode::Atmosphere)
    lut_cache_->restore(luts_, graph, executor_.pool(), luts_.resolved_orders());
  return compile(graph);
}

}  // namespace skyglass::renderer
