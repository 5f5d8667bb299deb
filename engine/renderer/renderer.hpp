#pragma once
// The renderer behind the CLI and (later) the public API: it owns the passes and
// the graph executor, builds each frame's render graph for the loaded scene, and
// returns the frame in host memory.
#include "engine/atmosphere/atmosphere_parameters.hpp"
#include "engine/atmosphere/lut_settings.hpp"
#include "engine/core/buffer.hpp"
#include "engine/renderer/gpu_scene.hpp"
#include "engine/scene/scene.hpp"
#include "engine/atmosphere/cache_keys.hpp"
#include "passes/atmosphere/aerial_perspective_node.hpp"
#include "passes/atmosphere/atmosphere_luts.hpp"
#include "passes/atmosphere/lut_cache.hpp"
#include "passes/atmosphere/sky_view_node.hpp"
#include "passes/atmosphere/sky_visibility_node.hpp"
#include "passes/atmospheric_lighting_pass.hpp"
#include "passes/deferred_lighting_pass.hpp"
#include "passes/exposure_pass.hpp"
#include "passes/gbuffer_pass.hpp"
#include "passes/lens_warp_pass.hpp"
#include "passes/readback_pass.hpp"
#include "passes/tonemap_pass.hpp"
#include "passes/transparency/transparency.hpp"
#include "rendergraph/compiled_graph.hpp"
#include "rendergraph/executor/executor.hpp"
#include "shaders/shared/lighting_types.hpp"

#include <glm/glm.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace skyglass::renderer {

enum class LightingMode {
  Plain,       ///< one sun + constant ambient, black background: the cost baseline
  Atmosphere,  ///< Bruneton precomputed scattering: sky, sun, aerial perspective
};

/// How the atmosphere mode evaluates sky and aerial perspective (docs/fast-sky-path.md).
enum class SkyPath {
  Full,  ///< the 4D Bruneton tables per pixel (reference quality)
  Fast,  ///< per-frame sky-view LUT + aerial-perspective froxels (Hillaire 2020); full above the atmosphere
};

/// Sizes of the fast sky path's per-frame tables.
struct FastSkySettings {
  uint32_t sky_view_width = 192;   ///< azimuth texels (sun side to anti-sun side)
  uint32_t sky_view_height = 108;  ///< zenith texels, even: half sky rays, half ground rays
  glm::uvec3 froxels{32, 32, 32};  ///< screen x, screen y, distance slices
  /// Sky skipping (docs/sky-skipping.md) proves "no background" by reading every
  /// pixel, and saves the sky view's cost per texel: it is tried only while the
  /// frame has at most this many pixels per sky-view texel. On lavapipe 22.3 a
  /// sky-view texel costs about as much as ~50-100 depth texels, so the default
  /// (64) tries it up to ~1.3 Mpixel with the default table (1280x720 yes,
  /// 1920x1080 no: there the proof cost as much as it saved).
  uint32_t sky_skip_pixels_per_texel = 64;
  friend bool operator==(const FastSkySettings&, const FastSkySettings&) = default;
};

struct FrameSettings {
  uint32_t width = 1280;
  uint32_t height = 720;
  LightingMode lighting = LightingMode::Plain;
  /// Exposure: a raw multiplier (plain mode's default), a manual EV100, or auto.
  passes::ExposureSettings::Mode exposure_mode = passes::ExposureSettings::Mode::Multiplier;
  float exposure = 1.0f;  ///< multiplier, or EV100
  float exposure_compensation_ev = 0.0f;
  glm::vec3 sun_direction = glm::normalize(glm::vec3(0.4f, 0.8f, 0.45f));  ///< towards the sun, world (+Y up)
  // Plain mode.
  glm::vec3 sun_illuminance{3.0f};
  glm::vec3 ambient{0.25f, 0.28f, 0.35f};
  glm::vec3 sky_color{0.0f};
  // Atmosphere mode.
  atmosphere::AtmosphereParameters atmosphere = atmosphere::earth();
  atmosphere::LutSettings luts;
  double altitude_offset_m = 0.0;  ///< world y = 0 is this altitude above the ground
  bool sun_disc = true;
  SkyPath sky_path = SkyPath::Full;
  FastSkySettings fast_sky;
  /// Fast sky path: when the previous frame showed no background, prove on the GPU
  /// from this frame's depth whether any pixel does, and discard the sky-view
  /// table's work when none does (docs/sky-skipping.md). false forces the table on.
  bool skip_hidden_sky = true;
  /// Atmosphere mode: shade the background and the surface pixels in two draws
  /// that the depth test picks from the G-buffer depth, so neither runs the other
  /// kind's shader code (on lavapipe a branch runs both of its sides). false: one
  /// draw for every pixel, the reference the split is tested against (the same
  /// image; docs/lighting-cost.md).
  bool split_lighting_by_depth = true;
  bool time_each_pass = false;  ///< exact per-pass wall-clock times (one submit per pass)
  /// Leave out of the G-buffer the opaque draws whose world bounds lie outside
  /// the view frustum (the image is the same: they cover no pixel). Off only to
  /// check that claim.
  bool frustum_culling = true;
  /// Draw each material with a G-buffer pipeline variant that compiles in only
  /// the textures and alpha test it uses (passes/gbuffer_variant.hpp); the image
  /// is the same. Off only to check that claim and to measure the gain.
  bool gbuffer_material_variants = true;
  /// How BLEND materials are drawn; a scene without any adds no transparency pass.
  passes::TransparencySettings transparency;
  /// A distorted camera: the frame is rendered as a pinhole view of
  /// source_width x source_height (the ViewSetup's projection must be that
  /// view's), then LensWarpPass resamples it into width x height through `map`
  /// (width * height source pixel positions; negative = outside the lens).
  struct LensWarp {
    uint32_t source_width = 0, source_height = 0;
    std::shared_ptr<const std::vector<glm::vec2>> map;  ///< uploaded again only when the pointer changes
  };
  std::optional<LensWarp> lens_warp;
};

struct Frame {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<float> radiance;   ///< linear HDR RGBA, row-major, top row first
  std::vector<float> distance;   ///< metres from the camera; +inf for sky
  std::vector<uint8_t> ldr;      ///< tonemapped sRGB RGBA8
  /// Units of `radiance`: "relative" (plain mode) or "W m^-2 sr^-1 nm^-1" (spectral,
  /// at the wavelengths named by `wavelengths_nm`).
  std::string radiance_units;
  std::string wavelengths_nm;
  rg::FrameStats stats;  ///< of the final render (a frame re-rendered after a pool overflow reports the last)
  bool has_transparency = false;  ///< the scene had BLEND draws, so a transparency technique ran
  /// The fast sky path lit this frame (false on the full path, which also serves
  /// SkyPath::Fast while the camera is above the top of the atmosphere).
  bool fast_sky = false;
  float fast_sky_far_m = 0.0f;  ///< fast path: the froxels' depth range (scene extent or far plane)
  /// The graph classified sky visibility on the GPU (the "sky_visibility" node ran and
  /// the sky-view table was conditional on it; stats.conditional says what it decided).
  bool sky_classified = false;
  passes::TransparencyStats transparency;
  /// Atmosphere tables this frame took from the disk cache instead of computing
  /// them, and those it computed and wrote there (cache stage names).
  std::vector<std::string> lut_stages_restored, lut_stages_stored;
  uint32_t opaque_draws = 0;        ///< OPAQUE + MASK draws of the scene
  uint32_t opaque_draws_drawn = 0;  ///< of those, the ones the G-buffer drew (inside the frustum)
};

class Renderer {
 public:
  explicit Renderer(core::Context& ctx);

  /// Keeps the atmosphere tables in `options.directory` across processes
  /// (passes/atmosphere/lut_cache.hpp); an empty directory turns the cache off.
  void set_lut_cache(const passes::atmosphere::LutCacheOptions& options);
  /// Uploads a scene; replaces the previous one. `filtering` sets how its
  /// material textures are sampled.
  void load_scene(const scene::Scene& scene, const TextureFiltering& filtering = {});
  /// The loaded scene's material-texture anisotropy on this device (1 = off; 0 before a scene).
  float texture_anisotropy() const;
  /// Renders one frame from `view` and waits for it.
  Frame render(const scene::ViewSetup& view, const FrameSettings& settings);
  /// The transparency technique of the last frame with BLEND draws (null before one).
  const passes::TransparencyNode* transparency() const { return transparency_.get(); }
  /// The compiled frame graph for these settings, as Graphviz.
  std::string graph_dot(const FrameSettings& settings);
  /// The executor's persistent resources and cache keys (for tests and tools).
  const rg::ResourcePool& resources() const { return executor_.pool(); }

 private:
  void declare_frame(rg::RenderGraph& graph, const FrameSettings& settings, const glm::vec3& camera_position);
  void configure_atmosphere(const FrameSettings& settings);
  glm::vec3 channel_scale(const FrameSettings& settings) const;
  rg::CompiledGraph compile(const rg::RenderGraph& graph);
  void ensure_readback(uint32_t width, uint32_t height);
  void ensure_transparency(const passes::TransparencySettings& settings);
  void ensure_lens_map(const FrameSettings& settings);
  /// Whether this frame's graph proves sky visibility on the GPU (docs/sky-skipping.md).
  bool should_classify_sky(const FrameSettings& settings) const;
  /// Fills the lighting uniforms' fast-path fields and the two tables' cache keys
  /// for this view; returns whether the fast sky path runs.
  bool prepare_fast_sky(const scene::ViewSetup& view, const FrameSettings& settings,
                        gpu::AtmosphericLightingUniforms& uniforms);

  core::Context& ctx_;
  passes::GbufferPass gbuffer_;
  passes::DeferredLightingPass lighting_;
  passes::AtmosphericLightingPass atmospheric_lighting_;
  passes::ExposurePass exposure_;
  passes::TonemapPass tonemap_;
  passes::LensWarpPass lens_warp_;
  passes::atmosphere::AtmosphereLuts luts_;
  std::unique_ptr<passes::atmosphere::LutCache> lut_cache_;
  passes::atmosphere::SkyViewNode sky_view_;
  passes::atmosphere::AerialPerspectiveNode aerial_perspective_;
  passes::atmosphere::SkyVisibilityNode sky_visibility_;
  bool classify_sky_ = false;            // this frame's graph holds sky_visibility (set by render())
  bool previous_frame_saw_sky_ = false;  // a +inf distance in the last frame (false before the first)
  scene::Aabb scene_bounds_;
  bool fast_sky_ = false;  // this frame's sky path (set by render() before declare_frame)
  float fast_sky_far_m_ = 0.0f;
  uint64_t sky_view_key_ = 0, aerial_perspective_key_ = 0;
  bool luts_configured_ = false;
  atmosphere::CacheKeys luts_keys_;
  passes::ReadbackPass readback_;
  rg::Executor executor_;
  std::unique_ptr<GpuScene> scene_;
  passes::DrawList gbuffer_draws_;  // this frame's opaque draws (frustum-culled), set before declare_frame
  std::unique_ptr<passes::TransparencyNode> transparency_;
  passes::TransparencySettings transparency_settings_;
  core::Buffer camera_ubo_;
  core::Buffer lighting_ubo_;
  core::Buffer atmospheric_lighting_ubo_;
  core::Buffer readback_radiance_;
  core::Buffer readback_distance_;
  core::Buffer readback_ldr_;
  uint32_t readback_width_ = 0, readback_height_ = 0;
  core::Buffer lens_map_;
  const std::vector<glm::vec2>* lens_map_source_ = nullptr;  // the map lens_map_ holds
  std::shared_ptr<const std::vector<glm::vec2>> lens_map_keep_;
};

}  // namespace skyglass::renderer
