#version 460
// Scattering density J_k(r, mu, mu_s, nu): radiance of order k-1 (sky and ground
// bounce) arriving from every direction, scattered towards (mu, nu).
// Why it is fast: the incident radiance depends on (r, mu_s) and the incoming
// direction only, not on the outgoing one. So one workgroup per (r, mu_s) looks the
// tables up once per incoming direction into shared memory, and every (mu, nu) texel
// then only sums phase-weighted terms: Rayleigh's phase (1 + c^2) reduces to a
// 3x3 moment tensor (O(1) per texel), Mie's is summed over the directions and
// divided by the discrete integral of its phase, so that the quadrature conserves
// energy even for the narrow g = 0.8 lobe.
// Reads: transmittance, single Rayleigh/Mie or the previous multiple delta, the
// previous ground irradiance. Writes: the density table (its own grid size).
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
layout(local_size_x = 64) in;
#include "atmosphere/atmosphere_common.glsl"
#include "atmosphere/incident_radiance.glsl"
layout(set = 0, binding = ATMOSPHERE_SCATTERING_DENSITY_BINDING_TRANSMITTANCE) uniform sampler2D transmittance;
layout(set = 0, binding = ATMOSPHERE_SCATTERING_DENSITY_BINDING_SINGLE_RAYLEIGH) uniform sampler3D single_rayleigh;
layout(set = 0, binding = ATMOSPHERE_SCATTERING_DENSITY_BINDING_SINGLE_MIE) uniform sampler3D single_mie;
layout(set = 0, binding = ATMOSPHERE_SCATTERING_DENSITY_BINDING_MULTIPLE) uniform sampler3D previous_multiple;
layout(set = 0, binding = ATMOSPHERE_SCATTERING_DENSITY_BINDING_IRRADIANCE) uniform sampler2D previous_irradiance;
layout(set = 0, binding = ATMOSPHERE_SCATTERING_DENSITY_BINDING_OUT, rgba32f) uniform writeonly image3D out_density;

const uint k_max_directions = 16u * 32u;
shared vec4 s_direction[k_max_directions];  // xyz: incoming direction, w: solid angle
shared vec4 s_radiance[k_max_directions];   // rgb: radiance * solid angle
shared vec3 s_moments[64][7];               // per invocation: sum L, then L * w_a w_b (xx yy zz xy xz yz)

void main() {
  uvec4 target = pc.target_size, source = pc.source_size;
  uint r_i = gl_WorkGroupID.y, mu_s_i = gl_WorkGroupID.x, lid = gl_LocalInvocationIndex;
  float r, mu_ignored, mu_s, nu_ignored;
  bool ground_ignored;
  scattering_parameters(target, uvec3(mu_s_i, target.y / 2u, r_i), r, mu_ignored, mu_s, nu_ignored, ground_ignored);
  vec3 sun = vec3(safe_sqrt(1.0 - mu_s * mu_s), 0.0, mu_s);

  uint n_theta = pc.params.y, n_phi = 2u * n_theta, n_dirs = n_theta * n_phi;
  float d_theta = k_pi / float(n_theta), d_phi = 2.0 * k_pi / float(n_phi);
  uint previous_order = pc.params.x - 1u;
  vec3 albedo_over_pi = atmosphere.ground_albedo.rgb / k_pi;
  vec3 m[7] = vec3[7](vec3(0), vec3(0), vec3(0), vec3(0), vec3(0), vec3(0), vec3(0));
  for (uint i = lid; i < n_dirs; i += 64u) {
    float theta = (float(i / n_phi) + 0.5) * d_theta, phi = (float(i % n_phi) + 0.5) * d_phi;
    float cos_t = cos(theta), sin_t = sin(theta);
    vec3 w = vec3(cos(phi) * sin_t, sin(phi) * sin_t, cos_t);
    float solid_angle = d_theta * d_phi * sin_t;
    float nu_w = dot(sun, w);
    bool ground = ray_hits_ground(r, cos_t);
    vec3 l = incident_radiance(single_rayleigh, single_mie, previous_multiple, source, previous_order, r, cos_t, mu_s,
                               nu_w, ground);
    if (ground) {  // the ground, lit by irradiance of order k-2 (the sun itself for k = 2)
      float d = distance_to_bottom(r, cos_t);
      vec3 normal = (vec3(0.0, 0.0, r) + w * d) / ATMO_BOTTOM;
      vec3 e = irradiance_lookup(previous_irradiance, ATMO_BOTTOM, dot(normalize(normal), sun));
      l += transmittance_segment(transmittance, r, cos_t, d, true) * albedo_over_pi * e;
    }
    vec3 lw = l * solid_angle;
    s_direction[i] = vec4(w, solid_angle);
    s_radiance[i] = vec4(lw, 0.0);
    m[0] += lw;
    m[1] += lw * (w.x * w.x);
    m[2] += lw * (w.y * w.y);
    m[3] += lw * (w.z * w.z);
    m[4] += lw * (w.x * w.y);
    m[5] += lw * (w.x * w.z);
    m[6] += lw * (w.y * w.z);
  }
  for (int k = 0; k < 7; ++k) s_moments[lid][k] = m[k];
  barrier();
  for (int k = 0; k < 7; ++k) {
    vec3 sum = vec3(0.0);
    for (uint j = 0u; j < 64u; ++j) sum += s_moments[j][k];
    m[k] = sum;
  }

  float altitude = r - ATMO_BOTTOM;
  vec3 beta_r = atmosphere.rayleigh_scattering.rgb * rayleigh_density(altitude) * (3.0 / (16.0 * k_pi));
  vec3 beta_m = atmosphere.mie_scattering.rgb * mie_density(altitude);
  float g = atmosphere.mie_extinction.w;
  float g2 = 1.0 + g * g;
  uint texels = target.y * target.w;
  for (uint t = lid; t < texels; t += 64u) {
    uint mu_i = t / target.w, nu_i = t % target.w;
    uvec3 texel = uvec3(nu_i * target.z + mu_s_i, mu_i, r_i);
    float r_t, mu, mu_s_t, nu;
    bool ground;
    scattering_parameters(target, texel, r_t, mu, mu_s_t, nu, ground);
    // Outgoing direction in the frame where the sun lies in the xz plane.
    float sin_mu = safe_sqrt(1.0 - mu * mu), sin_s = safe_sqrt(1.0 - mu_s * mu_s);
    float cos_phi = sin_mu * sin_s > 1e-6 ? clamp((nu - mu * mu_s) / (sin_mu * sin_s), -1.0, 1.0) : 1.0;
    vec3 w = vec3(sin_mu * cos_phi, sin_mu * safe_sqrt(1.0 - cos_phi * cos_phi), mu);
    vec3 rayleigh = m[0] + w.x * w.x * m[1] + w.y * w.y * m[2] + w.z * w.z * m[3] +
                    2.0 * (w.x * w.y * m[4] + w.x * w.z * m[5] + w.y * w.z * m[6]);
    vec3 mie = vec3(0.0);
    float weight = 0.0;
    for (uint i = 0u; i < n_dirs; ++i) {
      vec4 dir = s_direction[i];
      float c = dot(w, dir.xyz);
      float t_ = g2 - 2.0 * g * c;
      float p = (1.0 + c * c) * inversesqrt(t_) / t_;
      mie += s_radiance[i].rgb * p;
      weight += dir.w * p;
    }
    vec3 j = beta_r * rayleigh + beta_m * (mie / max(weight, 1e-30));
    imageStore(out_density, ivec3(texel), vec4(encode_table(j, ground), 1.0));
  }
}
