#pragma once
// Where the sun's shadow cascades lie this frame: plain math, no device. The
// view from the camera out to the shadow distance is cut into slices along the
// camera's forward axis (the practical split scheme: lambda between logarithmic
// and uniform); each slice gets an orthographic view from the sun that holds its
// bounding sphere, in a square whose size depends only on the camera's
// projection and the split distances, and whose centre is snapped to whole
// shadow-map texels. So a moving or turning camera moves the cascades by whole
// texels only and shadow edges do not shimmer (stabilised cascades). The depth
// range along the sun holds every caster of the scene, so nothing between the
// sun and a receiver is clipped. Cascades whose slice holds no part of the
// scene are not drawn.
#include "engine/include/skyglass/enums.hpp"
#include "engine/scene/aabb.hpp"
#include "shaders/shared/shadow_types.hpp"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>

namespace skyglass::passes {

/// The sun's shadow, as the engine is configured (api::config_of checks the ranges).
struct ShadowSettings {
  bool enabled = false;
  uint32_t cascades = 4;       ///< 1..SHADOW_MAX_CASCADES
  uint32_t resolution = 2048;  ///< texels per cascade side, 256..8192
  ShadowFilter filter = ShadowFilter::Pcss;
  float max_distance_m = 150.0f;  ///< along the camera's forward axis; beyond it surfaces are lit
  float near_m = 0.1f;            ///< where the first slice starts
  float split_lambda = 0.75f;     ///< 0 uniform, 1 logarithmic splits
  float normal_offset_texels = 0.5f;
  float depth_bias_texels = 1.0f;
  float pcf_radius_texels = 1.5f;
  float pcss_max_radius_texels = 12.0f;

  bool operator==(const ShadowSettings&) const = default;
};

/// The camera as the cascades need it.
struct ShadowCamera {
  glm::vec3 position{0.0f};
  glm::vec3 forward{0.0f, 0.0f, -1.0f};  ///< unit
  /// Rays through the four corners of the image, each scaled so that its
  /// component along `forward` is 1 (a point at view depth d is position + d * ray).
  std::array<glm::vec3, 4> corner_rays{};
};

struct ShadowCascades {
  gpu::ShadowUniforms uniforms{};  ///< params.x 0: no shadow this frame
  std::array<bool, SHADOW_MAX_CASCADES> drawn{};
  uint32_t drawn_count() const;
  /// Split distances along the forward axis: cascade i covers [splits[i], splits[i + 1]].
  std::array<float, SHADOW_MAX_CASCADES + 1> splits{};
};

/// The practical split distances for `s` (near_m .. max_distance_m).
std::array<float, SHADOW_MAX_CASCADES + 1> cascade_splits(const ShadowSettings& s);

/// The cascades for a sun in direction `to_sun` (unit, towards the sun) and the
/// casters' world bounds `casters` (the scene's opaque and MASK draws). With
/// shadows off, an empty scene or the sun at or below the horizon, no cascade is
/// drawn and params.x is 0. `tan_sun_radius` sizes PCSS penumbras.
ShadowCascades fit_cascades(const ShadowSettings& s, const ShadowCamera& camera, const glm::vec3& to_sun,
                            const scene::Aabb& casters, float tan_sun_radius);

/// The world bounds `box` projected into cascade `c`'s square overlap it (casters outside are left out).
bool caster_in_cascade(const ShadowCascades& cascades, uint32_t c, const scene::Aabb& box);

}  // namespace skyglass::passes
