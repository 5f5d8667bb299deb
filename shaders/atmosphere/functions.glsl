// Render-time atmosphere functions: what the lighting (and `skyglass sky`) call.
// Declare, before including this file:
//   #extension GL_GOOGLE_include_directive : require
//   #include "shared/atmosphere_types.h"
//   layout(std140, set = S, binding = B) uniform AtmosphereBlock { AtmosphereUniforms atmosphere; };
//   (a fragment shader: a readonly buffer instead, atmosphere/frame_blocks.glsl says why)
// and bind the four tables the precomputation made (AtmosphereLuts):
//   sampler2D transmittance (RGBA32F optical depth), sampler3D scattering and sampler3D single_mie
//   (RGBA16F or RGBA32F), sampler2D irradiance (RGBA32F); all linear filtering,
//   clamp-to-edge addressing, SHADER_READ_ONLY_OPTIMAL.
// Positions are planet-centred in km (camera-relative world metres / 1000 plus
// (0, 0, bottom + camera altitude)); directions are unit vectors; radiance is
// spectral (W m^-2 sr^-1 nm^-1 at 680/550/440 nm); multiply by
// atmosphere.radiance_to_luminance and sum for cd m^-2.
//
//   vec3 atmosphere_sky_radiance(sampler2D transmittance, sampler3D scattering, sampler3D single_mie,
//                                vec3 camera, vec3 view_ray, vec3 sun_direction, out vec3 transmittance_out);
//     Light scattered into the ray (all orders), no sun disc and no ground radiance.
//     transmittance_out: to the top of the atmosphere, 0 when the ray hits the ground,
//     1 when it misses the atmosphere. Cameras above the top are moved to the entry point.
//   vec3 atmosphere_sky_radiance_to_point(sampler2D transmittance, sampler3D scattering, sampler3D single_mie,
//                                         vec3 camera, vec3 point, vec3 sun_direction, out vec3 transmittance_out);
//     Aerial perspective: in-scattering between camera and point, clamped >= 0 (the
//     difference of two table values cancels on short rays), with transmittance_out
//     between them. `point` must be inside the atmosphere.
//   vec3 atmosphere_inscatter_along(sampler2D transmittance, sampler3D scattering, sampler3D single_mie,
//                                   vec3 camera, vec3 view_ray, vec3 point, bool to_top, vec3 sun_direction,
//                                   out vec3 transmittance_out);
//     Both of the above in one code path (to_top: the sky), for shaders that shade sky
//     and surfaces in one pass: on lavapipe a divergent branch costs both of its sides.
//   vec3 atmosphere_sun_and_sky_irradiance(sampler2D transmittance, sampler2D irradiance, vec3 point,
//                                          vec3 normal, vec3 sun_direction, out vec3 sky_irradiance);
//     Returns the sun's irradiance on a surface at `point` with `normal`; sky_irradiance
//     gets the sky's (the table's horizontal value times (1 + n.up) / 2).
//   vec3 atmosphere_transmittance_between(sampler2D transmittance, vec3 a, vec3 b);
//     Transmittance of the segment a -> b (both inside the atmosphere).
//   vec3 atmosphere_point_km(vec3 camera_km, vec3 camera_world, vec3 world);
//     Planet-centred km of a world point (camera-relative, lifted onto the ground).
//   vec3 atmosphere_solar_radiance();  radiance of the sun disc (for the caller's sun disc).
#ifndef SKYGLASS_ATMOSPHERE_FUNCTIONS_GLSL
#define SKYGLASS_ATMOSPHERE_FUNCTIONS_GLSL

#include "atmosphere/lookups.glsl"

vec3 atmosphere_solar_radiance() {
  float alpha = atmosphere.solar_irradiance.w;
  return atmosphere.solar_irradiance.rgb / (k_pi * alpha * alpha);
}

// Moves a camera above the top to where its ray enters the atmosphere; false when it misses.
bool atmosphere_enter(inout vec3 camera, vec3 view_ray, out float r, out float r_mu) {
  r = length(camera);
  r_mu = dot(camera, view_ray);
  if (r <= ATMO_TOP) return true;
  float disc = r_mu * r_mu - (r - ATMO_TOP) * (r + ATMO_TOP);
  if (disc < 0.0) return false;
  float t = -r_mu - sqrt(disc);
  if (t < 0.0) return false;
  camera += view_ray * t;
  r = ATMO_TOP;
  r_mu += t;
  return true;
}

// Combined table (single Rayleigh + multiple / Rayleigh phase) and single Mie, phases applied.
vec3 atmosphere_inscatter(sampler3D scattering, sampler3D single_mie, float r, float mu, float mu_s, float nu,
                          bool ground, float mie_scale) {
  uvec4 size = atmosphere.scattering_size;
  vec3 s = ray_scattering_lookup(scattering, size, r, mu, mu_s, nu, ground);
  vec3 m = mie_ray_scattering_lookup(single_mie, size, r, mu, mu_s, nu, ground) * mie_scale;
  return s * rayleigh_phase(nu) + m * mie_phase(atmosphere.mie_extinction.w, nu);
}

vec3 atmosphere_sky_radiance(sampler2D transmittance, sampler3D scattering, sampler3D single_mie, vec3 camera,
                             vec3 view_ray, vec3 sun_direction, out vec3 transmittance_out) {
  float r, r_mu;
  transmittance_out = vec3(1.0);
  if (!atmosphere_enter(camera, view_ray, r, r_mu)) return vec3(0.0);
  r = clamp_radius(r);
  float mu = clamp_cosine(r_mu / r);
  float mu_s = clamp_cosine(dot(camera, sun_direction) / r);
  float nu = clamp_cosine(dot(view_ray, sun_direction));
  bool ground = ray_hits_ground(r, mu);  // decided once, passed to every lookup
  transmittance_out = ground ? vec3(0.0) : transmittance_to_top(transmittance, r, mu);
  return max(atmosphere_inscatter(scattering, single_mie, r, mu, mu_s, nu, ground, 1.0), vec3(0.0));
}

// The in-scattering along a ray from `camera` (inside or above the atmosphere) with
// direction `view_ray` that either ends at `point` (to_top false: aerial perspective,
// view_ray = normalize(point - camera)) or leaves the atmosphere (to_top true: the sky
// behind a background pixel, `point` unused). transmittance_out: between camera and
// point, or to the top (0 when the ray hits the ground). Both cases run the same
// instructions and lookups, selected per pixel rather than branched: lavapipe runs
// every side of a divergent branch for all the pixels of a SIMD group, so a shader
// that shades sky and surfaces in one pass pays one set of lookups instead of the
// sum of both (docs/lighting-cost.md). to_top reads the point-side tables too and
// ignores them.
vec3 atmosphere_inscatter_along(sampler2D transmittance, sampler3D scattering, sampler3D single_mie, vec3 camera,
                                vec3 view_ray, vec3 point, bool to_top, vec3 sun_direction,
                                out vec3 transmittance_out) {
  float r, r_mu;
  transmittance_out = vec3(1.0);
  if (!atmosphere_enter(camera, view_ray, r, r_mu)) return vec3(0.0);
  r = clamp_radius(r);
  float mu = clamp_cosine(r_mu / r);
  float mu_s = clamp_cosine(dot(camera, sun_direction) / r);
  float nu = clamp_cosine(dot(view_ray, sun_direction));
  bool ground = ray_hits_ground(r, mu);  // decided once, passed to every lookup
  float d = to_top ? distance_to_top(r, mu) : length(point - camera);
  if (!ground && !to_top) {
    // Sky rays just above the horizon: both table values come from texels whose
    // family boundary float cannot place exactly; keep a small margin above it.
    float mu_horizon = -safe_sqrt(1.0 - (ATMO_BOTTOM / r) * (ATMO_BOTTOM / r));
    mu = max(mu, mu_horizon + 0.004);
  }
  transmittance_out = transmittance_segment_or_to_top(transmittance, r, mu, d, ground, to_top);
  float r_p = clamp_radius(radius_after(r, mu, d));
  float mu_p = clamp_cosine((r * mu + d) / r_p);
  float mu_s_p = clamp_cosine((r * mu_s + d * nu) / r_p);
  // With the sun below the horizon, single Mie is tiny and its difference noisy: fade it
  // (aerial perspective only; the sky keeps its full single Mie, as it has no difference).
  float mie_scale = to_top ? 1.0 : smoothstep(0.0, 0.01, mu_s);
  uvec4 size = atmosphere.scattering_size;
  vec3 s_far = ray_scattering_lookup(scattering, size, r_p, mu_p, mu_s_p, nu, ground);
  vec3 m_far = mie_ray_scattering_lookup(single_mie, size, r_p, mu_p, mu_s_p, nu, ground);
  vec3 s = ray_scattering_lookup(scattering, size, r, mu, mu_s, nu, ground) -
           (to_top ? vec3(0.0) : transmittance_out * s_far);
  vec3 m = mie_ray_scattering_lookup(single_mie, size, r, mu, mu_s, nu, ground) -
           (to_top ? vec3(0.0) : transmittance_out * m_far);
  s = max(s, vec3(0.0));
  m = max(m, vec3(0.0)) * mie_scale;
  return s * rayleigh_phase(nu) + m * mie_phase(atmosphere.mie_extinction.w, nu);
}

vec3 atmosphere_sky_radiance_to_point(sampler2D transmittance, sampler3D scattering, sampler3D single_mie,
                                      vec3 camera, vec3 point, vec3 sun_direction, out vec3 transmittance_out) {
  return atmosphere_inscatter_along(transmittance, scattering, single_mie, camera, normalize(point - camera), point,
                                    false, sun_direction, transmittance_out);
}

// The same with the sun's transmittance to `point` already known (a caller that
// shares that lookup with another use, e.g. the fast path's sun disc).
vec3 atmosphere_sun_and_sky_irradiance_given(sampler2D irradiance, vec3 point, vec3 normal, vec3 sun_direction,
                                             vec3 sun_transmittance, out vec3 sky_irradiance) {
  float r = length(point);
  vec3 up = point / r;
  float mu_s = clamp_cosine(dot(up, sun_direction));
  // Above the top the whole atmosphere lies below the local horizon: no sky light from above.
  sky_irradiance = r > ATMO_TOP ? vec3(0.0)
                                : irradiance_lookup(irradiance, r, mu_s) * (1.0 + dot(normal, up)) * 0.5;
  return atmosphere.solar_irradiance.rgb * sun_transmittance *
         max(dot(normal, sun_direction), 0.0);
}

// The transmittance-table coordinates of the sun ray from `point` (inside or above
// the atmosphere); false when it misses the atmosphere (transmittance 1).
bool atmosphere_sun_ray(vec3 point, vec3 sun_direction, out float r, out float mu_s) {
  float r_mu;
  vec3 p = point;
  bool inside = atmosphere_enter(p, sun_direction, r, r_mu);
  r = clamp_radius(r);
  mu_s = clamp_cosine(r_mu / r);
  return inside;
}

// Sunlight reaching `point`, for points inside or above the atmosphere.
vec3 atmosphere_sun_transmittance(sampler2D transmittance, vec3 point, vec3 sun_direction) {
  float r, mu_s;
  if (!atmosphere_sun_ray(point, sun_direction, r, mu_s)) return vec3(1.0);
  return transmittance_to_sun(transmittance, r, mu_s);
}

vec3 atmosphere_sun_and_sky_irradiance(sampler2D transmittance, sampler2D irradiance, vec3 point, vec3 normal,
                                       vec3 sun_direction, out vec3 sky_irradiance) {
  return atmosphere_sun_and_sky_irradiance_given(irradiance, point, normal, sun_direction,
                                                 atmosphere_sun_transmittance(transmittance, point, sun_direction),
                                                 sky_irradiance);
}

// Planet-centred km of a world point, from camera-relative offsets (float keeps
// its precision that way: the planet centre is 6360 km away). Geometry below
// the ground is lifted onto it, where the tables end.
vec3 atmosphere_point_km(vec3 camera_km, vec3 camera_world, vec3 world) {
  vec3 point_km = camera_km + (world - camera_world) * 0.001;
  if (length(point_km) < ATMO_BOTTOM) point_km = normalize(point_km) * ATMO_BOTTOM;
  return point_km;
}

vec3 atmosphere_transmittance_between(sampler2D transmittance, vec3 a, vec3 b) {
  float r = clamp_radius(length(a));
  vec3 dir = normalize(b - a);
  float mu = clamp_cosine(dot(a, dir) / length(a));
  return transmittance_segment(transmittance, r, mu, length(b - a), ray_hits_ground(r, mu));
}

#endif
