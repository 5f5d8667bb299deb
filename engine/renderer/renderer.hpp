#pragma once
// The renderer behind the public API (skyglass::Engine): it owns the passes and
// the graph executor, builds each frame's render graph for the loaded scene, and
// returns the frame in host memory.
#include "engine/atmosphere/cache_keys.hpp"
#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "engine/core/sampler.hpp"
#include "engine/renderer/frame_composition.hpp"
#include "engine/renderer/frame_settings.hpp"
#include "engine/renderer/gpu_scene.hpp"
#include "engine/scene/scene.hpp"
#include "passes/atmosphere/aerial_perspective_node.hpp"
#include "passes/atmosphere/atmosphere_luts.hpp"
#include "passes/atmosphere/lut_cache.hpp"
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
#include "rendergraph/compiled_graph.hpp"
#include "rendergraph/executor/executor.hpp"
#include "shaders/shared/lighting_types.hpp"

#include <glm/glm.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace skyglass::renderer {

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
  uint32_t shadow_cascades = 0;  ///< shadow cascades drawn (0: no shadow pass ran)
  /// Atmosphere tables this frame took from the disk cache instead of computing
  /// them, and those it computed and wrote there (cache stage names).
  std::vector<std::string> lut_stages_restored, lut_stages_stored;
  /// A pass of the atmosphere's table precomputation ran in this frame (the tables
  /// were new: changed parameters, and not on disk).
  bool atmosphere_tables_computed = false;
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
  /// Composes into `graph` and compiles the frame graph of a first frame with
  /// `settings` (every opaque draw, the camera at the world origin, no table
  /// computed yet unless the disk cache holds it): the graph graph_dot() shows.
  /// Needs no device: on a core::NoDevice context it gives CPU tests the real
  /// frame graph of every mode.
  rg::CompiledGraph first_frame_graph(const FrameSettings& settings, rg::RenderGraph& graph);
  /// The executor's persistent resources and cache keys (for tests and tools).
  const rg::ResourcePool& resources() const { return executor_.pool(); }

 private:
  void configure_atmosphere(const FrameSettings& settings);
  rg::CompiledGraph compile(const rg::RenderGraph& graph);
  void ensure_readback(uint32_t width, uint32_t height);
  void ensure_transparency(const passes::TransparencySettings& settings);
  void ensure_lens_map(const FrameSettings& settings);
  /// Fills the lighting uniforms' fast-path fields and the two tables' cache keys
  /// for this view; returns whether the fast sky path runs.
  bool prepare_fast_sky(const scene::ViewSetup& view, const FrameSettings& settings,
                        gpu::AtmosphericLightingUniforms& uniforms, uint64_t& sky_view_key,
                        uint64_t& aerial_perspective_key) const;
  /// Lends this renderer's nodes and resources to one composition of `shape`.
  FrameContext frame_context(const FrameShape& shape, const passes::DrawList& opaque_draws,
                             const glm::vec3& camera_position, const passes::ShadowCascades& cascades,
                             const FrameSettings& settings) const;
  /// This frame's cascades for `camera`, uploaded to the shadow uniforms.
  passes::ShadowCascades prepare_shadows(const FrameSettings& settings, const passes::ShadowCamera& camera);

  core::Context& ctx_;
  passes::GbufferNode gbuffer_;
  passes::PlainLightingNode lighting_;
  passes::AtmosphericLightingNode atmospheric_lighting_;
  passes::ExposureNode exposure_;
  passes::TonemapNode tonemap_;
  passes::LensWarpNode lens_warp_;
  passes::atmosphere::AtmosphereLuts luts_;
  std::unique_ptr<passes::atmosphere::LutCache> lut_cache_;
  passes::atmosphere::SkyViewNode sky_view_;
  passes::atmosphere::AerialPerspectiveNode aerial_perspective_;
  passes::atmosphere::SkyVisibilityNode sky_visibility_;
  bool previous_frame_saw_sky_ = false;  // a +inf distance in the last frame (false before the first)
  scene::Aabb scene_bounds_;
  bool luts_configured_ = false;
  atmosphere::CacheKeys luts_keys_;
  passes::ReadbackNode readback_;
  rg::Executor executor_;
  std::unique_ptr<GpuScene> scene_;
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
  passes::ShadowMapNode shadow_map_;
  core::Buffer shadow_ubo_;
  core::Image no_shadow_map_;  // the 1x1 stand-in of frames without shadows
  core::Sampler shadow_compare_, shadow_depth_;
};

}  // namespace skyglass::renderer
