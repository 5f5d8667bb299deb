// Atmosphere geometry and table parameterization (planet-centred km).
// The includer declares `AtmosphereUniforms atmosphere` (shared/atmosphere_types.h)
// before including this file.
//
// Layout of the tables (tc(x, n) = 0.5/n + x (1 - 1/n) keeps lookups on texel
// centres at both ends, so nothing is extrapolated):
//   H = sqrt(top^2 - bottom^2), rho = sqrt(r^2 - bottom^2) (distance to the horizon).
//   Transmittance T(r, mu), sky rays only, stored as optical depth (T = exp(-texel)): u = tc((d - d_min) / (d_max - d_min)), d the
//     distance to the top, d_min = top - r, d_max = rho + H; v = tc(rho / H).
//   Scattering S(r, mu, mu_s, nu), 4D packed in 3D: x = nu slice * N_mu_s + mu_s texel,
//     y = mu, z = r. r: tc(rho / H). mu is split at the horizon, each half holding one
//     ray family so that filtering never mixes ground and sky rays:
//       ground rays, u in [0, 0.5): u = 0.5 - 0.5 tc(x, N_mu/2), x = (d - (r - bottom)) / (rho - (r - bottom)),
//         d the distance to the ground (centre = nadir, left edge = horizon);
//       sky rays, u in (0.5, 1]: u = 0.5 + 0.5 tc(x, N_mu/2), x as for transmittance
//         (centre = zenith, right edge = horizon).
//     mu_s: a = (d - d_min) / (d_max - d_min) for the distance d to the top from the
//       ground along mu_s (d_min = top - bottom, d_max = H), A the same at mu_s_min;
//       u = tc(max(1 - a / A, 0) / (1 + a)); suns below mu_s_min clamp to the edge texel.
//     nu: (nu + 1) / 2 over N_nu slices that include both ends, blended by hand.
//     Texels of the ray-integrated tables hold S / s(d), d the ray's length (ground rays
//     d / (1 + d / 1 km), sky rays d / 100 km); sky-ray rows store the logarithm
//     (lookups.glsl, ray_length_scale and encode_table).
//   Irradiance E(r, mu_s): u = tc((mu_s + 1) / 2), v = tc((r - bottom) / (top - bottom)).
#ifndef SKYGLASS_ATMOSPHERE_PARAMETERIZATION_GLSL
#define SKYGLASS_ATMOSPHERE_PARAMETERIZATION_GLSL

const float k_pi = 3.14159265358979;

#define ATMO_BOTTOM (atmosphere.radii.x)
#define ATMO_TOP (atmosphere.radii.y)
#define ATMO_MU_S_MIN (atmosphere.radii.z)
#define ATMO_H (atmosphere.radii.w)

float safe_sqrt(float a) { return sqrt(max(a, 0.0)); }
float clamp_cosine(float mu) { return clamp(mu, -1.0, 1.0); }
float clamp_radius(float r) { return clamp(r, ATMO_BOTTOM, ATMO_TOP); }

// r^2 - bottom^2 written as a product: no cancellation at the ground.
float rho_squared(float r) { return max((r - ATMO_BOTTOM) * (r + ATMO_BOTTOM), 0.0); }

// Each distance is the smaller or larger root of d^2 + 2 r mu d + (r^2 - R^2) = 0.
// Where the root is a difference of two nearly equal terms (an upward ray near the
// top, any ground ray near the ground: -r mu and the square root are ~6000 km and
// differ by metres, below float's 0.5 m resolution there) it is taken as
// (r^2 - R^2) / (other root) instead: short rays keep their length to 1e-7
// relative, which the tables' S / d needs (lookups.glsl, ray_length_scale).
float distance_to_top(float r, float mu) {
  float c = (ATMO_TOP - r) * (ATMO_TOP + r);
  float root = safe_sqrt(c + r * r * mu * mu);
  return max(mu > 0.0 ? c / (r * mu + root) : -r * mu + root, 0.0);
}

float distance_to_bottom(float r, float mu) {
  float disc = r * r * mu * mu - rho_squared(r);
  float far_root = -r * mu + safe_sqrt(disc);
  // A ray that misses the ground (disc < 0) gets the distance to its lowest point.
  return disc >= 0.0 && far_root > 0.0 ? rho_squared(r) / far_root : max(-r * mu, 0.0);
}

// Tested on the discriminant itself, never through a NaN (Vulkan does not promise IEEE NaN rules).
bool ray_hits_ground(float r, float mu) { return mu < 0.0 && r * r * mu * mu - rho_squared(r) >= 0.0; }

float distance_to_nearest_boundary(float r, float mu, bool ground) {
  return ground ? distance_to_bottom(r, mu) : distance_to_top(r, mu);
}

// Radius and sun/view cosines after travelling d along (mu); r_d^2 - bottom^2 is
// formed without subtracting large squares.
float radius_after(float r, float mu, float d) {
  return sqrt(max(d * d + 2.0 * r * mu * d + r * r, 0.0));
}
float altitude_after(float r, float mu, float d) {
  float rd = radius_after(r, mu, d);
  return max((d * d + 2.0 * r * mu * d + rho_squared(r)) / (rd + ATMO_BOTTOM), 0.0);
}

float texcoord_from_unit(float x, float n) { return 0.5 / n + x * (1.0 - 1.0 / n); }
float unit_from_texcoord(float u, float n) { return (u - 0.5 / n) / (1.0 - 1.0 / n); }

// ---- transmittance table ----
vec2 transmittance_uv(float r, float mu) {
  float rho = sqrt(rho_squared(r));
  float d = distance_to_top(r, mu);
  float d_min = ATMO_TOP - r, d_max = rho + ATMO_H;
  float x_mu = (d - d_min) / (d_max - d_min);
  return vec2(texcoord_from_unit(x_mu, float(atmosphere.table_sizes.x)),
              texcoord_from_unit(rho / ATMO_H, float(atmosphere.table_sizes.y)));
}

void transmittance_r_mu(vec2 uv, out float r, out float mu) {
  float x_mu = unit_from_texcoord(uv.x, float(atmosphere.table_sizes.x));
  float x_r = unit_from_texcoord(uv.y, float(atmosphere.table_sizes.y));
  float rho = ATMO_H * x_r;
  r = sqrt(rho * rho + ATMO_BOTTOM * ATMO_BOTTOM);
  float d_min = ATMO_TOP - r, d_max = rho + ATMO_H;
  float d = d_min + x_mu * (d_max - d_min);
  mu = d == 0.0 ? 1.0 : clamp_cosine((ATMO_H * ATMO_H - rho * rho - d * d) / (2.0 * r * d));
}

// ---- irradiance table ----
vec2 irradiance_uv(float r, float mu_s) {
  return vec2(texcoord_from_unit(mu_s * 0.5 + 0.5, float(atmosphere.table_sizes.z)),
              texcoord_from_unit((r - ATMO_BOTTOM) / (ATMO_TOP - ATMO_BOTTOM), float(atmosphere.table_sizes.w)));
}

void irradiance_r_mu_s(uvec2 texel, out float r, out float mu_s) {
  float x_mu_s = float(texel.x) / float(atmosphere.table_sizes.z - 1u);
  float x_r = float(texel.y) / float(atmosphere.table_sizes.w - 1u);
  r = ATMO_BOTTOM + x_r * (ATMO_TOP - ATMO_BOTTOM);
  mu_s = clamp_cosine(2.0 * x_mu_s - 1.0);
}

// ---- 4D scattering tables (size = r, mu, mu_s, nu) ----
float mu_s_edge() {  // "A": the mu_s coordinate of mu_s_min
  float d_min = ATMO_TOP - ATMO_BOTTOM, d_max = ATMO_H;
  return (distance_to_top(ATMO_BOTTOM, ATMO_MU_S_MIN) - d_min) / (d_max - d_min);
}

vec4 scattering_uvwz(uvec4 size, float r, float mu, float mu_s, float nu, bool ground) {
  float rho2 = rho_squared(r), rho = sqrt(rho2);
  float u_r = texcoord_from_unit(rho / ATMO_H, float(size.x));
  float r_mu = r * mu;
  float disc = r_mu * r_mu - rho2;
  float half_mu = float(size.y / 2u);
  float u_mu;
  if (ground) {
    float d = -r_mu - safe_sqrt(disc);
    float d_min = r - ATMO_BOTTOM, d_max = rho;
    float x = d_max == d_min ? 0.0 : clamp((d - d_min) / (d_max - d_min), 0.0, 1.0);
    u_mu = 0.5 - 0.5 * texcoord_from_unit(x, half_mu);
  } else {
    float d = -r_mu + safe_sqrt(disc + ATMO_H * ATMO_H);
    float d_min = ATMO_TOP - r, d_max = rho + ATMO_H;
    float x = clamp((d - d_min) / (d_max - d_min), 0.0, 1.0);
    u_mu = 0.5 + 0.5 * texcoord_from_unit(x, half_mu);
  }
  float d_min = ATMO_TOP - ATMO_BOTTOM, d_max = ATMO_H;
  float a = (distance_to_top(ATMO_BOTTOM, mu_s) - d_min) / (d_max - d_min);
  float A = mu_s_edge();
  float u_mu_s = texcoord_from_unit(max(1.0 - a / A, 0.0) / (1.0 + a), float(size.z));
  float u_nu = clamp(nu * 0.5 + 0.5, 0.0, 1.0);
  return vec4(u_nu, u_mu_s, u_mu, u_r);
}

// Inverse of scattering_uvwz at the texel centres of a table of `size`.
void scattering_parameters(uvec4 size, uvec3 texel, out float r, out float mu, out float mu_s, out float nu,
                           out bool ground) {
  uint nu_i = texel.x / size.z, mu_s_i = texel.x % size.z;
  float rho = ATMO_H * float(texel.z) / float(size.x - 1u);
  r = sqrt(rho * rho + ATMO_BOTTOM * ATMO_BOTTOM);
  uint half_mu = size.y / 2u;
  ground = texel.y < half_mu;
  if (ground) {
    float x = float(half_mu - 1u - texel.y) / float(half_mu - 1u);
    float d_min = r - ATMO_BOTTOM, d_max = rho;
    float d = d_min + (d_max - d_min) * x;
    mu = d == 0.0 ? -1.0 : clamp_cosine(-(rho * rho + d * d) / (2.0 * r * d));
  } else {
    float x = float(texel.y - half_mu) / float(half_mu - 1u);
    float d_min = ATMO_TOP - r, d_max = rho + ATMO_H;
    float d = d_min + (d_max - d_min) * x;
    mu = d == 0.0 ? 1.0 : clamp_cosine((ATMO_H * ATMO_H - rho * rho - d * d) / (2.0 * r * d));
  }
  float x_mu_s = float(mu_s_i) / float(size.z - 1u);
  float A = mu_s_edge();
  float a = (A - x_mu_s * A) / (1.0 + x_mu_s * A);
  float d_min = ATMO_TOP - ATMO_BOTTOM, d_max = ATMO_H;
  float d = d_min + min(a, A) * (d_max - d_min);
  mu_s = d == 0.0 ? 1.0 : clamp_cosine((ATMO_H * ATMO_H - d * d) / (2.0 * ATMO_BOTTOM * d));
  nu = -1.0 + 2.0 * float(nu_i) / float(size.w - 1u);
  // Only cosines of a real triangle of directions exist.
  float spread = safe_sqrt((1.0 - mu * mu) * (1.0 - mu_s * mu_s));
  nu = clamp(nu, mu * mu_s - spread, mu * mu_s + spread);
}

#endif
