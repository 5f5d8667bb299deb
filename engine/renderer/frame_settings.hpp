#pragma once
// What the renderer is asked for each frame, in two halves: the engine
// configuration (RenderConfig) and the frame's own inputs (FrameInputs).
#include "engine/atmosphere/atmosphere_parameters.hpp"
#include "engine/atmosphere/lut_settings.hpp"
#include "engine/include/skyglass/enums.hpp"
#include "passes/exposure_node.hpp"
#include "passes/shadow_cascades.hpp"
#include "passes/transparency/transparency.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace skyglass::renderer {

enum class LightingMode {
  Plain,       ///< one sun + constant ambient, black background: the cost baseline
  Atmosphere,  ///< Bruneton precomputed scattering: sky, sun, aerial perspective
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

/// Engine configuration: what a rig sets once (EngineOptions) and the frames
/// share: output size, lighting mode and its tables, sky path, transparency
/// technique and the switches that exist to check a claim (the image stays the
/// same with them off). Changing it may rebuild pipelines or tables.
struct RenderConfig {
  uint32_t width = 1280;
  uint32_t height = 720;
  LightingMode lighting = LightingMode::Plain;
  // Plain mode.
  glm::vec3 sun_illuminance{3.0f};
  glm::vec3 ambient{0.25f, 0.28f, 0.35f};
  glm::vec3 sky_color{0.0f};
  // Atmosphere mode.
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
  bool split_lighting = true;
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
  /// The sun's cascaded shadow map (off: no shadow pass, every surface sunlit).
  passes::ShadowSettings shadows;
};

/// What each frame brings (FrameRequest, with the scene file's defaults): the
/// sun, the air it shines through, exposure, the lens and timing. A change of
/// `atmosphere` rebuilds the atmosphere tables; nothing else here costs more
/// than the frame.
struct FrameInputs {
  /// Exposure: a raw multiplier (plain mode's default), a manual EV100, or auto.
  ExposureMode exposure_mode = ExposureMode::Multiplier;
  float exposure = 1.0f;  ///< multiplier, or EV100
  float exposure_compensation_ev = 0.0f;
  glm::vec3 sun_direction = glm::normalize(glm::vec3(0.4f, 0.8f, 0.45f));  ///< towards the sun, world (+Y up)
  /// The atmosphere of this frame: Earth's, with the scene file's overrides and
  /// the frame's visibility applied (atmosphere mode only).
  atmosphere::AtmosphereParameters atmosphere = atmosphere::earth();
  bool time_each_pass = false;  ///< exact per-pass wall-clock times (one submit per pass)
  /// A distorted camera: the frame is rendered as a pinhole view of
  /// source_width x source_height (the ViewSetup's projection must be that
  /// view's), then LensWarpNode resamples it into width x height through `map`
  /// (width * height source pixel positions; negative = outside the lens).
  struct LensWarp {
    uint32_t source_width = 0, source_height = 0;
    std::shared_ptr<const std::vector<glm::vec2>> map;  ///< uploaded again only when the pointer changes
  };
  std::optional<LensWarp> lens_warp;
};

/// What Renderer::render() takes: the configuration and this frame's inputs.
/// The public API builds the two halves in one place each
/// (engine/api/frame_request.hpp: config_of, inputs_of).
struct FrameSettings : RenderConfig, FrameInputs {
  FrameSettings() = default;
  FrameSettings(const RenderConfig& config, const FrameInputs& inputs) : RenderConfig(config), FrameInputs(inputs) {}
};

}  // namespace skyglass::renderer
