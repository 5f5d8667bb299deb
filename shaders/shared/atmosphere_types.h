// Atmosphere structs shared by C++ and GLSL (see gpu_types.h for the convention:
// vec4/uvec4 members only, so std140, std430 and C++ agree). Lengths are in km
// and coefficients in km^-1 on the GPU: float keeps ~0.5 m resolution at the
// ground that way, and the tables' parameterization works in planet-centred km.
#ifndef SKYGLASS_ATMOSPHERE_TYPES_H
#define SKYGLASS_ATMOSPHERE_TYPES_H

// The atmosphere and the LUT layout (uniform buffer). Filled by
// skyglass::atmosphere::make_uniforms().
struct AtmosphereUniforms {
  vec4 solar_irradiance;       // rgb: W m^-2 nm^-1 at the top; w: sun angular radius (rad)
  vec4 rayleigh_scattering;    // rgb: km^-1 at the ground; w: 1 / scale height (km^-1)
  vec4 mie_scattering;         // rgb: km^-1 at the ground; w: 1 / scale height (km^-1)
  vec4 mie_extinction;         // rgb: km^-1 at the ground; w: Cornette-Shanks g
  vec4 absorption_extinction;  // rgb: km^-1 at the ozone peak; w: unused
  vec4 absorption_profile;     // x: bottom, y: peak, z: top altitude (km); w: unused
  vec4 ground_albedo;          // rgb; w: unused
  vec4 radii;                  // x: bottom, y: top (km), z: mu_s_min, w: H = sqrt(top^2 - bottom^2)
  uvec4 scattering_size;       // r, mu, mu_s, nu of the scattering tables
  uvec4 table_sizes;           // transmittance width (mu), height (r); irradiance width (mu_s), height (r)
  vec4 radiance_to_luminance;  // rgb: cd m^-2 per W m^-2 sr^-1 nm^-1 at each channel's wavelength
  vec4 spare;
};

// Push constants of the precomputation dispatches (one struct for all steps).
struct AtmospherePrecomputeConstants {
  uvec4 target_size;  // 4D size of the table this dispatch writes (r, mu, mu_s, nu) or (w, h, 0, 0)
  uvec4 source_size;  // 4D size of the table it samples (density grid for multiple scattering)
  uvec4 params;       // x: order, y: density theta samples, z: 1 = first order of an accumulation,
                      // w: integration segments along each ray (single / multiple scattering)
};

// Push constants of the query dispatch (skyglass sky, tests).
struct AtmosphereQueryConstants {
  uvec4 params;  // x: query count, y: mode (0 sky view, 1 table lookups), z: order count (0 = no tables but T)
};

#endif
