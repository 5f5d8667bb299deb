// Radiance of a ray that leaves the scene (a background pixel): the sky's
// in-scattering, or, for a ray that reaches the planet beyond the scene, its
// ground (the atmosphere's ground albedo, lit by sun and sky) seen through the
// aerial perspective. No sun disc: the caller adds it. The full lighting path
// calls this per background pixel, the fast path once per sky-view LUT texel.
// Needs atmosphere/functions.glsl and atmosphere/surface_lighting.glsl, and the
// samplers transmittance_lut, scattering_lut, single_mie_lut, irradiance_lut.
#ifndef SKYGLASS_ATMOSPHERE_BACKGROUND_GLSL
#define SKYGLASS_ATMOSPHERE_BACKGROUND_GLSL

// Whether the ray from camera_km (inside or above the atmosphere) reaches the ground.
bool atmosphere_ray_reaches_ground(vec3 camera_km, vec3 view_ray) {
  float r = length(camera_km);
  float r_mu = dot(camera_km, view_ray);
  float disc = r_mu * r_mu - (r * r - ATMO_BOTTOM * ATMO_BOTTOM);
  return disc >= 0.0 && -r_mu - sqrt(disc) > 0.0;
}

// `ground`: the ray's family, decided once by the caller (atmosphere_ray_reaches_ground
// for a pixel, the texel's half for the sky-view LUT). transmittance_out: to the top
// of the atmosphere along a sky ray, 0 along a ground ray.
vec3 atmosphere_background_radiance(vec3 camera_km, vec3 view_ray, vec3 sun, bool ground, out vec3 transmittance_out) {
  if (!ground)
    return atmosphere_sky_radiance(transmittance_lut, scattering_lut, single_mie_lut, camera_km, view_ray, sun,
                                   transmittance_out);
  float r = length(camera_km);
  float r_mu = dot(camera_km, view_ray);
  float disc = max(r_mu * r_mu - (r * r - ATMO_BOTTOM * ATMO_BOTTOM), 0.0);
  float t_ground = max(-r_mu - sqrt(disc), 0.0);
  vec3 ground_km = camera_km + view_ray * t_ground;
  vec3 n = normalize(ground_km);
  vec3 to_ground_t;
  vec3 inscatter = atmosphere_sky_radiance_to_point(transmittance_lut, scattering_lut, single_mie_lut, camera_km,
                                                    ground_km, sun, to_ground_t);
  vec3 surface = atmosphere_surface_radiance(ground_km, n, -view_ray, sun, atmosphere.ground_albedo.rgb, 0.0, 1.0, 1.0);
  transmittance_out = vec3(0.0);
  return surface * to_ground_t + inscatter;
}

#endif
