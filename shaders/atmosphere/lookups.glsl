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
// Every 4D table (single Rayleigh and Mie, scattering densities, multiple-scattering
// deltas and their sum) stores its sky-ray half (rays that reach the top of the
// atmosphere) as the natural logarithm of the value, so that the hardware filter
// and the blend between nu slices interpolate geometrically there; the ground-ray
// half stays linear (the mu split keeps the halves from being filtered together).
// Sky-ray values are exponential in the coordinates along which they change
// fastest: Mie at the tangent point of a grazing ray falls e-fold per 1.2 km of
// tangent altitude, the sun's transmittance at the terminator by decades within
// one mu_s texel, and a linear blend there read up to 22 % off between texels
// (docs/atmosphere-luts.md). Ground rays are short and near-linear where they matter (the road in
// front of a camera, or below an aircraft, whose view towards the nadir spans
// one mu texel), and the geometric blend read them up to 2x further off than the
// linear one. fp16 keeps 11 bits of a logarithm: 0.1 % rounding within e^+-4 of 1
// (day-time sky values, see ray_length_scale), 0.4 % down to e^-16. Zero (the
// earth's shadow) is stored as the floor, e^-80.
const float k_log_table_floor = -80.0;
vec3 encode_table(vec3 value, bool ground) {
  return ground ? value : max(log(max(value, vec3(1e-35))), vec3(k_log_table_floor));
}
vec3 decode_table(vec3 stored, bool ground) { return ground ? stored : exp(stored); }

// log_offset: subtracted from a sky-ray value before it is exponentiated (the single
// Mie table's density factor, mie_log_offset); 0 for every other table.
vec3 scattering_lookup_offset(sampler3D table, uvec4 size, float r, float mu, float mu_s, float nu, bool ground,
                              float log_offset) {
  vec4 uvwz = scattering_uvwz(size, clamp_radius(r), clamp_cosine(mu), clamp_cosine(mu_s), clamp_cosine(nu), ground);
  float x = uvwz.x * float(size.w - 1u);
  float slice = floor(x);
  float f = x - slice;
  float n = float(size.w);
  vec3 a = texture(table, vec3((slice + uvwz.y) / n, uvwz.z, uvwz.w)).rgb;
  vec3 b = texture(table, vec3((min(slice + 1.0, n - 1.0) + uvwz.y) / n, uvwz.z, uvwz.w)).rgb;
  return decode_table(mix(a, b, f) - (ground ? 0.0 : log_offset), ground);
}
vec3 scattering_lookup(sampler3D table, uvec4 size, float r, float mu, float mu_s, float nu, bool ground) {
  return scattering_lookup_offset(table, size, r, mu, mu_s, nu, ground, 0.0);
}

// The ray-integrated tables (single Rayleigh and Mie, multiple scattering and its
// per-order deltas) store each ray's radiance divided by a function s of its
// length d (to the ground, or to the top of the atmosphere). Near the ground
// S ~ beta T_sun d, with d ~ altitude for nadir rays but ~ sqrt(altitude) for
// grazing ones, so S itself is far from linear between the first r texels (ground,
// 62 m up) and read 1.5-7x too high a few metres up; upward rays near the top
// shrink to nothing the same way, and their S = 0 at the top texel would pull the
// logarithmic interpolation to zero between the last two r texels. S / d is smooth
// at both ends and tends to the local scattering there.
//   ground rays (linear): s = d / (1 + d / 1 km), saturating so that a 300 km
//     ray's value does not underflow fp16;
//   sky rays (logarithmic, no underflow): s = d / 100 km, the unit keeping the
//     logarithms of day-time values within +-4.
// At d = 0 a texel holds the limit: the integrand at the start / s'(0).
const float k_ground_scale_km = 1.0;
const float k_sky_length_unit_km = 100.0;
float length_scale(float d, bool ground) {
  return ground ? d / (1.0 + d / k_ground_scale_km) : d / k_sky_length_unit_km;
}
float length_scale_slope_at_zero(bool ground) { return ground ? 1.0 : 1.0 / k_sky_length_unit_km; }
float ray_length_scale(float r, float mu, bool ground) {
  return length_scale(distance_to_nearest_boundary(clamp_radius(r), clamp_cosine(mu), ground), ground);
}
vec3 ray_scattering_lookup(sampler3D table, uvec4 size, float r, float mu, float mu_s, float nu, bool ground) {
  return scattering_lookup(table, size, r, mu, mu_s, nu, ground) * ray_length_scale(r, mu, ground);
}

// The single-Mie table's sky rows hold S / s(d) further divided by the Mie density
// at the ray's lowest point (the viewer, or the tangent point of a downward sky
// ray): log S + h_low / H_M. Mie falls e-fold per 1.2 km of that altitude, and the
// r texels are uniform in rho, so h ~ rho^2 / 2R: between two r texels a linear
// blend of log S reads h up to (rho spacing)^2 / 8R = 16 m off, a 1.3 % error of
// every Mie value; the exact h_low of the query removes it. Rayleigh's
// 8 km scale makes the same error 0.2 %, and its table holds the multiple orders
// too, so it keeps S / s(d). Ground rows (linear, lowest point on the ground) keep
// it too; the spectral projection removes the offset and restores it per texel.
float lowest_altitude(float r, float mu) {
  if (mu >= 0.0) return max(r - ATMO_BOTTOM, 0.0);
  // r sqrt(1 - mu^2) - bottom = (rho^2 - r^2 mu^2) / (r sqrt(1 - mu^2) + bottom): no
  // difference of two ~6360 km numbers.
  float r_mu = r * mu;
  return max(rho_squared(r) - r_mu * r_mu, 0.0) / (r * safe_sqrt(1.0 - mu * mu) + ATMO_BOTTOM);
}
float mie_log_offset(float r, float mu, bool ground) {
  return ground ? 0.0 : lowest_altitude(clamp_radius(r), clamp_cosine(mu)) * atmosphere.mie_scattering.w;
}
vec3 mie_ray_scattering_lookup(sampler3D table, uvec4 size, float r, float mu, float mu_s, float nu, bool ground) {
  return scattering_lookup_offset(table, size, r, mu, mu_s, nu, ground, mie_log_offset(r, mu, ground)) *
         ray_length_scale(r, mu, ground);
}

#endif
