// Radiance of scattering order k-1 arriving at radius r from direction (mu, nu),
// the input of the order-k density and irradiance integrals. Order 1 comes from
// the two single-scattering tables (phase functions applied here), later orders
// from the multiple-scattering delta of the previous order (stored with phase).
#ifndef SKYGLASS_ATMOSPHERE_INCIDENT_RADIANCE_GLSL
#define SKYGLASS_ATMOSPHERE_INCIDENT_RADIANCE_GLSL

vec3 incident_radiance(sampler3D single_rayleigh, sampler3D single_mie, sampler3D previous_multiple, uvec4 size,
                       uint previous_order, float r, float mu, float mu_s, float nu, bool ground) {
  if (previous_order == 1u) {
    vec3 rayleigh = ray_scattering_lookup(single_rayleigh, size, r, mu, mu_s, nu, ground);
    vec3 mie = mie_ray_scattering_lookup(single_mie, size, r, mu, mu_s, nu, ground);
    return rayleigh * rayleigh_phase(nu) + mie * mie_phase(atmosphere.mie_extinction.w, nu);
  }
  return ray_scattering_lookup(previous_multiple, size, r, mu, mu_s, nu, ground);
}
#endif
