// Body of atmosphere_single_scattering_fp16/_fp32.comp: the includer defines TABLE_FORMAT
// (rgba16f or rgba32f), since storage images need their format in the shader
// (lavapipe lacks shaderStorageImage{Read,Write}WithoutFormat).
// Single scattering S1(r, mu, mu_s, nu) for Rayleigh and Mie, without the phase
// functions (the renderer applies them, so the tables stay smooth in nu).
// Reads the transmittance table; writes the two single-scattering tables.
// Along the ray, each segment's scatterer density uses the log-linear rule and
// the transmittance product the trapezoid rule.
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
#include "atmosphere/atmosphere_common.glsl"
layout(set = 0, binding = 1) uniform sampler2D transmittance;
layout(set = 0, binding = 2, TABLE_FORMAT) uniform writeonly image3D out_rayleigh;
layout(set = 0, binding = 3, TABLE_FORMAT) uniform writeonly image3D out_mie;

const int k_segments = 50;

void main() {
  uvec4 size = pc.target_size;
  uvec3 texel;
  if (!texel_in_table(size, texel)) return;
  float r, mu, mu_s, nu;
  bool ground;
  scattering_parameters(size, texel, r, mu, mu_s, nu, ground);
  float step = distance_to_nearest_boundary(r, mu, ground) / float(k_segments);
  float inv_hr = atmosphere.rayleigh_scattering.w, inv_hm = atmosphere.mie_scattering.w;
  vec3 rayleigh = vec3(0.0), mie = vec3(0.0), g0 = vec3(0.0);
  float h0 = 0.0;
  for (int i = 0; i <= k_segments; ++i) {
    float d = float(i) * step;
    float r_d = clamp_radius(radius_after(r, mu, d));
    float h1 = altitude_after(r, mu, d);
    float mu_s_d = clamp_cosine((r * mu_s + d * nu) / r_d);
    vec3 g1 = transmittance_segment(transmittance, r, mu, d, ground) * transmittance_to_sun(transmittance, r_d, mu_s_d);
    if (i > 0) {
      vec3 g = 0.5 * (g0 + g1);
      rayleigh += g * log_linear_segment(exp(-h0 * inv_hr), exp(-h1 * inv_hr), -h0 * inv_hr, -h1 * inv_hr, step);
      mie += g * log_linear_segment(exp(-h0 * inv_hm), exp(-h1 * inv_hm), -h0 * inv_hm, -h1 * inv_hm, step);
    }
    g0 = g1;
    h0 = h1;
  }
  vec3 sun = atmosphere.solar_irradiance.rgb;
  imageStore(out_rayleigh, ivec3(texel), vec4(rayleigh * sun * atmosphere.rayleigh_scattering.rgb, 1.0));
  imageStore(out_mie, ivec3(texel), vec4(mie * sun * atmosphere.mie_scattering.rgb, 1.0));
}
