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

// Where a ray from camera_km that reaches the ground meets it (the camera itself for
// a ray that does not).
vec3 atmosphere_ground_point(vec3 camera_km, vec3 view_ray) {
  float r = length(camera_km);
  float r_mu = dot(camera_km, view_ray);
  float disc = max(r_mu * r_mu - (r * r - ATMO_BOTTOM * ATMO_BOTTOM), 0.0);
  return camera_km + view_ray * max(-r_mu - sqrt(disc), 0.0);
}

// `ground`: the ray's family, decided once by the caller (atmosphere_ray_reaches_ground
// for a pixel, the texel's half for the sky-view LUT). transmittance_out: to the top
// of the atmosphere along a sky ray, 0 along a ground ray. Sky and ground rays share
// one code path (atmosphere_inscatter_along says why); the ground's lighting is
// evaluated for sky rays too and dropped.
vec3 atmosphere_background_radiance(vec3 camera_km, vec3 view_ray, vec3 sun, bool ground, out vec3 transmittance_out) {
  vec3 ground_km = atmosphere_ground_point(camera_km, view_ray);
  vec3 n = normalize(ground_km);
  vec3 to_end_t;
  vec3 ray = ground ? normalize(ground_km - camera_km) : view_ray;
  vec3 inscatter = atmosphere_inscatter_along(transmittance_lut, scattering_lut, single_mie_lut, camera_km, ray,
                                              ground_km, !ground, sun, to_end_t);
  vec3 surface = atmosphere_surface_radiance(ground_km, n, -view_ray, sun, atmosphere.ground_albedo.rgb, 0.0, 1.0, 1.0);
  transmittance_out = ground ? vec3(0.0) : to_end_t;
  return ground ? surface * to_end_t + inscatter : inscatter;
}

#endif
