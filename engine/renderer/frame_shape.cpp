#include "engine/renderer/frame_shape.hpp"

#include "engine/atmosphere/gpu_uniforms.hpp"

namespace skyglass::renderer {

glm::uvec2 render_size(const FrameSettings& s) {
  return s.lens_warp ? glm::uvec2(s.lens_warp->source_width, s.lens_warp->source_height)
                     : glm::uvec2(s.width, s.height);
}

bool classify_sky(const FrameSettings& s, bool fast_sky, const SkyClassificationFacts& facts) {
  if (!fast_sky || !s.skip_hidden_sky || !facts.device_can_skip || facts.previous_frame_saw_sky) return false;
  // The proof reads every pixel; the table it may save costs per texel.
  const glm::uvec2 size = render_size(s);
  const uint64_t texels = uint64_t(s.fast_sky.sky_view_width) * s.fast_sky.sky_view_height;
  if (uint64_t(size.x) * size.y > uint64_t(s.fast_sky.sky_skip_pixels_per_texel) * texels) return false;
  return facts.sky_view_would_run;
}

glm::vec3 channel_scale(const FrameSettings& s) {
  if (s.lighting == LightingMode::Plain) return glm::vec3(1.0f);
  // The solar spectrum maps to grey whose luminance equals its photometric
  // luminance (sum of channel x luminous efficacy).
  const atmosphere::Rgb k = atmosphere::radiance_to_luminance();
  const atmosphere::Rgb& e = s.atmosphere.solar_irradiance;
  const double sun_luminance = e[0] * k[0] + e[1] * k[1] + e[2] * k[2];
  return glm::vec3(float(sun_luminance / e[0]), float(sun_luminance / e[1]), float(sun_luminance / e[2]));
}

FrameShape frame_shape(const FrameSettings& s, bool fast_sky, const SkyClassificationFacts& sky, bool has_blend_draws,
                       uint64_t sky_view_key, uint64_t aerial_perspective_key) {
  FrameShape shape;
  shape.render_size = render_size(s);
  shape.output_size = glm::uvec2(s.width, s.height);
  shape.lighting = s.lighting;
  shape.fast_sky = s.lighting == LightingMode::Atmosphere && fast_sky;
  shape.classify_sky = classify_sky(s, shape.fast_sky, sky);
  shape.transparency = has_blend_draws;
  shape.lens_warp = s.lens_warp.has_value();
  shape.split_lighting = s.split_lighting;
  shape.material_variants = s.gbuffer_material_variants;
  shape.fast_sky_tables = s.fast_sky;
  shape.sky_view_key = sky_view_key;
  shape.aerial_perspective_key = aerial_perspective_key;
  shape.exposure = passes::ExposureSettings{s.exposure_mode, s.exposure, s.exposure_compensation_ev, channel_scale(s)};
  return shape;
}

}  // namespace skyglass::renderer
