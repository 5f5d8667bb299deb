#pragma once
// The shape of one frame's graph, decided once per frame from the settings and
// the facts of the moment (where the camera is, what the last frame showed, what
// the device can do). Everything the frame-composition functions branch on is
// here, so the graph a frame renders and the one `skyglass graph --dot` shows
// come from the same rules.
#include "engine/renderer/frame_settings.hpp"
#include "passes/exposure_node.hpp"

#include <glm/glm.hpp>

#include <cstdint>

namespace skyglass::renderer {

struct FrameShape {
  glm::uvec2 render_size{0};  ///< the scene's pinhole view (the lens warp's source, else the output)
  glm::uvec2 output_size{0};
  LightingMode lighting = LightingMode::Plain;
  bool fast_sky = false;      ///< the atmosphere's fast sky path lights this frame
  bool classify_sky = false;  ///< the sky view is conditional on a GPU proof of background pixels
  bool transparency = false;  ///< the scene has BLEND draws: a transparency technique runs
  bool shadows = false;       ///< at least one shadow cascade is drawn (passes/shadow_cascades.hpp)
  bool lens_warp = false;
  bool split_lighting = true;
  bool material_variants = true;
  FastSkySettings fast_sky_tables;
  uint64_t sky_view_key = 0, aerial_perspective_key = 0;  ///< fast path: the tables' cache keys
  passes::ExposureSettings exposure;
};

/// The facts besides the settings that decide the sky classification.
struct SkyClassificationFacts {
  bool device_can_skip = false;         ///< VK_EXT_conditional_rendering
  bool previous_frame_saw_sky = false;  ///< a frame that showed background most likely does again
  bool sky_view_would_run = true;       ///< the table's key changed (an unchanged one is skipped anyway)
};

/// Whether the frame proves on the GPU that it shows no background before the sky
/// view runs (docs/sky-skipping.md). Including the table is always correct; the
/// proof reads every pixel, so it is paid only where it can pay off.
bool classify_sky(const FrameSettings& settings, bool fast_sky, const SkyClassificationFacts& facts);

/// Lighting units -> photometric linear RGB: 1 in plain mode; with the atmosphere,
/// spectral radiance at 3 wavelengths white-balanced to the sun.
glm::vec3 channel_scale(const FrameSettings& settings);

/// The scene's render size: the output's, or the wide pinhole view a lens warp resamples.
glm::uvec2 render_size(const FrameSettings& settings);

/// The frame shape for `settings`: `fast_sky` (the fast path applies to this
/// camera), `sky` (what decides the classification, by classify_sky()),
/// `has_blend_draws` and the fast tables' keys are the facts of the moment.
FrameShape frame_shape(const FrameSettings& settings, bool fast_sky, const SkyClassificationFacts& sky,
                       bool has_blend_draws, uint64_t sky_view_key = 0, uint64_t aerial_perspective_key = 0);

}  // namespace skyglass::renderer
