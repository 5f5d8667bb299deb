// Density profiles, phase functions and the table lookups shared by the
// precomputation and the renderer. Textures are passed as arguments so that each
// caller binds them where it likes.
#ifndef SKYGLASS_ATMOSPHERE_LOOKUPS_GLSL
#define SKYGLASS_ATMOSPHERE_LOOKUPS_GLSL

#include "atmosphere/parameterization.glsl"

// ---- media ----
float rayleigh_density(float altitude) { return exp(-altitude * atmosphere.rayleigh_scattering.w); }
float mie_density(float altitude) { return exp(-altitude * atmosphere.mie_scattering.w); }
float ozone_density(float altitude) {
  vec3 p = atmosphere.absorption_profile.xyz;
  float rise = (altitude - p.x) / (p.y - p.x), fall = (p.z - altitude) / (p.z - p.y);
  return clamp(min(rise, fall), 0.0, 1.0);
}
vec3 extinction_at(float altitude) {
  return atmosphere.rayleigh_scattering.rgb * rayleigh_density(altitude) +
         atmosphere.mie_extinction.rgb * mie_density(altitude) +
         atmosphere.absorption_extinction.rgb * ozone_density(altitude);
}

// Integral over [0, step] of a density known at both ends whose logarithm varies
// linearly between them (exact for exponential profiles along vertical rays; the
// trapezoid rule is 8 % off for Mie with 1.2 km steps). log_a, log_b: the logs.
float log_linear_segment(float a, float b, float log_a, float log_b, float step) {
  float dl = log_a - log_b;
  return abs(dl) < 1e-3 ? step * 0.5 * (a + b) * (1.0 - dl * dl / 12.0) : step * (a - b) / dl;
}

// Same rule for a positive integrand known by its values at both ends of the segment,
// per channel; a zero end (the earth's shadow edge) falls back to the trapezoid.
vec3 log_linear_integral(vec3 a, vec3 b, float step) {
  vec3 out_value;
  for (int c = 0; c < 3; ++c) {
    if (a[c] <= 1e-35 || b[c] <= 1e-35) {
      out_value[c] = 0.5 * step * (a[c] + b[c]);
    } else {
      float dl = log(a[c]) - log(b[c]);
      out_value[c] = abs(dl) < 1e-3 ? step * 0.5 * (a[c] + b[c]) * (1.0 - dl * dl / 12.0) : step * (a[c] - b[c]) / dl;
    }
  }
  return out_value;
}

// ---- phase functions (sr^-1) ----
float rayleigh_phase(float nu) { return 3.0 / (16.0 * k_pi) * (1.0 + nu * nu); }
float mie_phase(float g, float nu) {
  float k = 3.0 / (8.0 * k_pi) * (1.0 - g * g) / (2.0 + g * g);
  float t = max(1.0 + g * g - 2.0 * g * nu, 1e-8);
  return k * (1.0 + nu * nu) / (t * sqrt(t));
}

// ---- transmittance ----
// The table holds optical depth (filtered linearly, then exponentiated).
vec3 optical_depth_to_top(sampler2D table, float r, float mu) {
  return texture(table, transmittance_uv(clamp_radius(r), clamp_cosine(mu))).rgb;
}
// To the top of the atmosphere along a ray that does not hit the ground.
vec3 transmittance_to_top(sampler2D table, float r, float mu) { return exp(-optical_depth_to_top(table, r, mu)); }

// Between the point at r and the point d further along mu. `ground` says which
// ray family the ray belongs to; decide it once per ray (never per sample).
// to_top: the whole ray to the top of the atmosphere instead (0 for a ground ray),
// with the same two lookups, selected rather than branched (atmosphere_inscatter_along).
vec3 transmittance_segment_or_to_top(sampler2D table, float r, float mu, float d, bool ground, bool to_top) {
  float r_d = clamp_radius(radius_after(r, mu, d));
  float mu_d = clamp_cosine((r * mu + d) / r_d);
  // Ground rays: read both ends looking up (-mu), where the table is defined. The
  // coordinates are selected, not the lookups: a ?: between two lookups is a branch,
  // and lavapipe would sample both of its sides.
  vec3 near = optical_depth_to_top(table, ground ? r_d : r, ground ? -mu_d : mu);
  vec3 far = optical_depth_to_top(table, ground ? r : r_d, ground ? -mu : mu_d);
  if (to_top) return ground ? vec3(0.0) : exp(-near);
  return exp(-max(near - far, vec3(0.0)));  // a difference of depths: no division, never above 1
}
vec3 transmittance_segment(sampler2D table, float r, float mu, float d, bool ground) {
  return transmittance_segment_or_to_top(table, r, mu, d, ground, false);
}

// Sunlight reaching radius r with sun cosine mu_s: the part of the sun disc above
// the horizon (linear fade over the disc) times the transmittance.
// sun_disc_above_horizon: that fraction alone, for a caller that read the
// transmittance itself.
float sun_disc_above_horizon(float r, float mu_s) {
  float sin_h = ATMO_BOTTOM / r;
  float cos_h = -safe_sqrt(1.0 - sin_h * sin_h);
  float alpha = atmosphere.solar_irradiance.w;
  return smoothstep(-sin_h * alpha, sin_h * alpha, mu_s - cos_h);
}
vec3 transmittance_to_sun(sampler2D table, float r, float mu_s) {
  return transmittance_to_top(table, r, mu_s) * sun_disc_above_horizon(r, mu_s);
}

// ---- irradiance (sky only; the direct sun term is analytic) ----
vec3 irradiance_lookup(sampler2D table, float r, float mu_s) {
  return texture(table, irradiance_uv(clamp_radius(r), clamp_cosine(mu_s))).rgb;
}

// ---- 4D scattering tables ----
vec3 scattering_lookup(sampler3D table, uvec4 size, float r, float mu, float mu_s, float nu, bool ground) {
  vec4 uvwz = scattering_uvwz(size, clamp_radius(r), clamp_cosine(mu), clamp_cosine(mu_s), clamp_cosine(nu), ground);
  float x = uvwz.x * float(size.w - 1u);
  float slice = floor(x);
  float f = x - slice;
  float n = float(size.w);
  vec3 a = texture(table, vec3((slice + uvwz.y) / n, uvwz.z, uvwz.w)).rgb;
  vec3 b = texture(table, vec3((min(slice + 1.0, n - 1.0) + uvwz.y) / n, uvwz.z, uvwz.w)).rgb;
  return mix(a, b, f);
}

// The ray-integrated tables (single Rayleigh and Mie, multiple scattering and its
// per-order deltas) store ground rays divided by s(d) = d / (1 + d / 1 km), d the
// distance to the ground. Near the ground S ~ beta T_sun d, with d ~ altitude for
// nadir rays but ~ sqrt(altitude) for grazing ones, so S itself is far from linear
// between the first r texels (ground, 62 m up) and read 1.5-7x too high a few
// metres up; S / d is smooth there and tends to the local scattering at the
// ground. s saturates at 1 km so that long ground rays keep their magnitude (S / d
// of a 300 km ray underflows fp16).
const float k_ground_scale_km = 1.0;
float ground_ray_scale(float r, float mu, bool ground) {
  if (!ground) return 1.0;
  float d = distance_to_bottom(clamp_radius(r), clamp_cosine(mu));
  return d / (1.0 + d / k_ground_scale_km);
}
vec3 ray_scattering_lookup(sampler3D table, uvec4 size, float r, float mu, float mu_s, float nu, bool ground) {
  return scattering_lookup(table, size, r, mu, mu_s, nu, ground) * ground_ray_scale(r, mu, ground);
}

#endif
