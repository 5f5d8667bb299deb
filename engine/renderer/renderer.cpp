#include "engine/renderer/renderer.hpp"

#include "engine/renderer/draw_culling.hpp"

#include "engine/atmosphere/gpu_uniforms.hpp"
#include "engine/core/context.hpp"
#include "shaders/shared/gpu_types.hpp"
#include "shaders/shared/lighting_types.hpp"
#include "passes/atmosphere/frame_blocks.hpp"
#include "passes/transparency/make_transparency.hpp"
#include "rendergraph/executor/imports.hpp"

#include <algorithm>
#include <cmath>

#include <cstring>
#include <stdexcept>

namespace skyglass::renderer {
namespace {

// Host-written uniforms: the queue submission makes host writes visible, so the
// graph only needs to know they arrive from the host.
constexpr rg::ResourceState k_host_written{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_WRITE_BIT,
                                           VK_IMAGE_LAYOUT_UNDEFINED};
// Scene buffers were uploaded and waited for before the frame.
constexpr rg::ResourceState k_uploaded{VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED};
constexpr rg::ResourceState k_host_read{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT,
                                        VK_IMAGE_LAYOUT_UNDEFINED};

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
                                core::MemoryUsage::Upload, "atmospheric_lighting") {}

void Renderer::configure_atmosphere(const FrameSettings& s) {
  // Re-upload only when something the tables depend on changed: the cached LUT
  // nodes then see unchanged keys and stay out of the frame.
  const atmosphere::CacheKeys keys = atmosphere::cache_keys(s.atmosphere, s.luts);
  if (luts_configured_ && keys == luts_keys_) return;
  luts_.configure(s.atmosphere, s.luts);
  luts_keys_ = keys;
  luts_configured_ = true;
}

glm::vec3 Renderer::channel_scale(const FrameSettings& s) const {
  if (s.lighting == LightingMode::Plain) return glm::vec3(1.0f);
  // Spectral radiance at 3 wavelengths -> photometric linear RGB, white-balanced
  // to the sun: the solar spectrum maps to grey whose luminance equals its
  // photometric luminance (sum of channel x luminous efficacy).
  const atmosphere::Rgb k = atmosphere::radiance_to_luminance();
  const atmosphere::Rgb& e = s.atmosphere.solar_irradiance;
  const double sun_luminance = e[0] * k[0] + e[1] * k[1] + e[2] * k[2];
  return glm::vec3(float(sun_luminance / e[0]), float(sun_luminance / e[1]), float(sun_luminance / e[2]));
}

void Renderer::set_lut_cache(const passes::atmosphere::LutCacheOptions& options) {
  lut_cache_.reset();
  if (!options.directory.empty()) lut_cache_ = std::make_unique<passes::atmosphere::LutCache>(ctx_, options);
}

void Renderer::load_scene(const scene::Scene& scene, const TextureFiltering& filtering) {
  gbuffer_draws_.items.clear();  // holds the old scene's image views
  scene_.reset();  // free the old scene's memory before uploading the new one
  scene_ = std::make_unique<GpuScene>(ctx_, scene, filtering);
  scene_bounds_ = scene.bounds;
}

float Renderer::texture_anisotropy() const {
  return scene_ ? scene_->max_anisotropy() : 0.0f;
}

bool Renderer::prepare_fast_sky(const scene::ViewSetup& view, const FrameSettings& s,
                                gpu::AtmosphericLightingUniforms& u) {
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
  sky_view_key_ = sky.add(uint64_t(f.sky_view_width)).add(uint64_t(f.sky_view_height)).value();
  atmosphere::Hasher froxel(common);
  for (int c = 0; c < 4; ++c) froxel.add(double(u.camera_km[c]));
  const glm::mat4 inverse_vp = glm::inverse(view.projection * view.view);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) froxel.add(double(inverse_vp[c][r]));
  for (int c = 0; c < 3; ++c) froxel.add(double(view.position[c]));
  froxel.add(far_m).add(uint64_t(f.froxels.x)).add(uint64_t(f.froxels.y)).add(uint64_t(f.froxels.z));
  aerial_perspective_key_ = froxel.value();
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

namespace {
// The size the scene is drawn at: the output's, or the wide pinhole view a lens warp resamples.
glm::uvec2 render_size(const FrameSettings& s) {
  return s.lens_warp ? glm::uvec2(s.lens_warp->source_width, s.lens_warp->source_height)
                     : glm::uvec2(s.width, s.height);
}
}  // namespace

void Renderer::declare_frame(rg::RenderGraph& graph, const FrameSettings& frame, const glm::vec3& camera_position) {
  // Everything up to the lens warp runs at the render size.
  FrameSettings s = frame;
  const glm::uvec2 size = render_size(frame);
  s.width = size.x;
  s.height = size.y;
  const rg::BufferHandle camera = rg::import_buffer(graph, camera_ubo_, k_host_written);
  const rg::BufferHandle vertices = rg::import_buffer(graph, scene_->vertices(), k_uploaded);
  const rg::BufferHandle indices = rg::import_buffer(graph, scene_->indices(), k_uploaded);
  const rg::BufferHandle materials = rg::import_buffer(graph, scene_->materials(), k_uploaded);

  passes::GbufferInputs in{camera, vertices, indices, materials, &gbuffer_draws_, s.width, s.height};
  in.material_variants = s.gbuffer_material_variants;
  const passes::GbufferOutputs gbuffer = gbuffer_.add(graph, in);
  passes::LightingOutputs lit;
  passes::TransparencyInputs transparent;
  if (s.lighting == LightingMode::Atmosphere) {
    const rg::BufferHandle atmo_lighting = rg::import_buffer(graph, atmospheric_lighting_ubo_, k_host_written);
    const passes::atmosphere::LutHandles luts = luts_.add(graph);
    passes::atmosphere::FastSkyHandles fast;
    if (fast_sky_) {
      const VkSampler linear = luts_.sampler().handle();
      // Only background pixels read the sky view: with the classification in the
      // graph, its dispatch is discarded on the GPU when this frame has none.
      const rg::BufferHandle sky_condition =
          classify_sky_ ? sky_visibility_.add(graph, gbuffer.depth, s.width, s.height) : rg::BufferHandle{};
      fast.sky_view = sky_view_.add(graph, luts, atmo_lighting, linear, s.fast_sky.sky_view_width,
                                    s.fast_sky.sky_view_height, sky_view_key_, sky_condition);
      const auto volume = aerial_perspective_.add(graph, luts, camera, atmo_lighting, linear, s.fast_sky.froxels,
                                                  aerial_perspective_key_);
      fast.aerial_inscatter = volume.inscatter;
      fast.aerial_transmittance = volume.transmittance;
    }
    lit = atmospheric_lighting_.add(graph, gbuffer, camera, atmo_lighting, luts, luts_.sampler().handle(), s.width,
                                    s.height, fast, s.split_lighting_by_depth);
    transparent.fast_sky = fast;
    transparent.lighting = atmo_lighting;
    transparent.atmosphere = true;
    transparent.luts = luts;
    transparent.lut_sampler = luts_.sampler().handle();
  } else {
    const rg::BufferHandle lighting = rg::import_buffer(graph, lighting_ubo_, k_host_written);
    lit = lighting_.add(graph, gbuffer, camera, lighting, s.width, s.height);
    transparent.lighting = lighting;
  }
  // Only a scene with BLEND draws gets a transparency technique in its graph.
  if (!scene_->blend_draws().items.empty()) {
    ensure_transparency(s.transparency);
    transparent.camera = camera;
    transparent.vertices = vertices;
    transparent.indices = indices;
    transparent.materials = materials;
    transparent.radiance = lit.radiance;
    transparent.depth = gbuffer.depth;
    transparent.draws = &scene_->blend_draws();
    transparent.camera_position = camera_position;
    transparent.width = s.width;
    transparent.height = s.height;
    lit.radiance = transparency_->add(graph, transparent);
  }
  if (frame.lens_warp) {
    const rg::BufferHandle map = rg::import_buffer(graph, lens_map_, k_host_written);
    lit = lens_warp_.add(graph, lit, map, s.width, s.height, frame.width, frame.height);
  }
  s.width = frame.width;
  s.height = frame.height;
  const glm::vec3 scale = channel_scale(s);
  const rg::BufferHandle exposure = exposure_.add(
      graph, lit.radiance, passes::ExposureSettings{s.exposure_mode, s.exposure, s.exposure_compensation_ev, scale});
  const rg::ImageHandle ldr = tonemap_.add(graph, lit.radiance, exposure, scale, s.width, s.height);

  const rg::BufferHandle rb_radiance =
      rg::import_buffer(graph, readback_radiance_, k_uploaded, k_host_read);
  const rg::BufferHandle rb_distance =
      rg::import_buffer(graph, readback_distance_, k_uploaded, k_host_read);
  const rg::BufferHandle rb_ldr = rg::import_buffer(graph, readback_ldr_, k_uploaded, k_host_read);
  readback_.add(graph, {{lit.radiance, rb_radiance}, {lit.distance, rb_distance}, {ldr, rb_ldr}});
}

rg::CompiledGraph Renderer::compile(const rg::RenderGraph& graph) {
  rg::CompileResult result = rg::compile(graph, executor_.compile_context(graph));
  if (!result.ok()) throw std::logic_error("frame graph does not compile:\n" + result.error_text());
  return std::move(*result.graph);
}

namespace {
// The proof reads every pixel; the table it may save costs per texel.
bool sky_proof_affordable(const FrameSettings& s) {
  const glm::uvec2 size = render_size(s);
  const uint64_t texels = uint64_t(s.fast_sky.sky_view_width) * s.fast_sky.sky_view_height;
  return uint64_t(size.x) * size.y <= uint64_t(s.fast_sky.sky_skip_pixels_per_texel) * texels;
}
}  // namespace

bool Renderer::should_classify_sky(const FrameSettings& s) const {
  // Including the sky view is always correct; omitting it needs the GPU's proof.
  // The proof costs a pass over the depth, paid only where it can pay off: the
  // table would run this frame (its key changed), and the last frame showed no
  // background (a frame that did most likely does again: include it outright).
  if (!fast_sky_ || !s.skip_hidden_sky || !ctx_.features().conditional_rendering) return false;
  if (previous_frame_saw_sky_ || !sky_proof_affordable(s)) return false;
  return executor_.pool().cache_key(passes::atmosphere::SkyViewNode::k_pass_name) != sky_view_key_;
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
    fast_sky_ = prepare_fast_sky(view, s, atmo);
    fast_sky_far_m_ = atmo.params.z;
    std::memcpy(atmospheric_lighting_ubo_.mapped(), &atmo, sizeof(atmo));
  }

  if (s.lighting != LightingMode::Atmosphere) fast_sky_ = false;
  if (s.frustum_culling) cull_to_frustum(scene_->opaque_draws(), view, gbuffer_draws_);
  else gbuffer_draws_ = scene_->opaque_draws();
  classify_sky_ = should_classify_sky(s);
  Frame frame;
  frame.sky_classified = classify_sky_;
  frame.opaque_draws = uint32_t(scene_->opaque_draws().items.size());
  frame.opaque_draws_drawn = uint32_t(gbuffer_draws_.items.size());
  frame.fast_sky = fast_sky_;
  frame.fast_sky_far_m = fast_sky_ ? fast_sky_far_m_ : 0.0f;
  frame.has_transparency = !scene_->blend_draws().items.empty();
  if (frame.has_transparency) {
    ensure_transparency(s.transparency);
    transparency_->begin_frame();
  }
  // A linked-list frame whose fragments overflowed the pool is rendered again
  // into the grown pool (same inputs, so the same image with every fragment).
  for (uint32_t attempt = 0;; ++attempt) {
    rg::RenderGraph graph;
    declare_frame(graph, s, view.position);
    const bool cached_luts = lut_cache_ && s.lighting == LightingMode::Atmosphere;
    if (cached_luts) {
      const std::vector<std::string> restored =
          lut_cache_->restore(luts_, graph, executor_.pool(), luts_.resolved_orders());
      frame.lut_stages_restored.insert(frame.lut_stages_restored.end(), restored.begin(), restored.end());
    }
    const rg::CompiledGraph compiled = compile(graph);
    if (classify_sky_) sky_visibility_.begin_frame();
    frame.stats = executor_.execute(graph, compiled, rg::ExecuteOptions{s.time_each_pass});
    if (cached_luts) {
      const std::vector<std::string> stored = lut_cache_->store(luts_, graph, executor_.pool(), luts_.resolved_orders());
      frame.lut_stages_stored.insert(frame.lut_stages_stored.end(), stored.begin(), stored.end());
    }
    if (!frame.has_transparency || !transparency_->after_frame() || attempt >= 3) break;
  }
  if (frame.has_transparency) frame.transparency = transparency_->stats();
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
  if (fast_sky_)
    previous_frame_saw_sky_ = classify_sky_ ? sky_visibility_.sky_visible()
                                            : std::any_of(frame.distance.begin(), frame.distance.end(),
                                                          [](float d) { return std::isinf(d); });
  return frame;
}

std::string Renderer::graph_dot(const FrameSettings& settings) {
  if (!scene_) throw std::logic_error("Renderer::graph_dot called before load_scene");
  ensure_readback(settings.width, settings.height);
  ensure_lens_map(settings);
  if (settings.lighting == LightingMode::Atmosphere) configure_atmosphere(settings);
  // The dump shows the fast path's nodes for a camera at the world origin.
  fast_sky_ = settings.lighting == LightingMode::Atmosphere && settings.sky_path == SkyPath::Fast;
  gbuffer_draws_ = scene_->opaque_draws();  // no view: every draw
  // ...and, where the device can skip it, the sky view conditional on the classification.
  classify_sky_ =
      fast_sky_ && settings.skip_hidden_sky && ctx_.features().conditional_rendering && sky_proof_affordable(settings);
  rg::RenderGraph graph;
  declare_frame(graph, settings, glm::vec3(0.0f));
  // Tables on disk count as computed: the dump shows their passes skipped.
  if (lut_cache_ && settings.lighting == LightingMode::Atmosphere)
    lut_cache_->restore(luts_, graph, executor_.pool(), luts_.resolved_orders());
  return compile(graph).to_dot(graph);
}

}  // namespace skyglass::renderer
