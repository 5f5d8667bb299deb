#version 460
// Compiled twice (shaders/CMakeLists.txt): TABLE_FORMAT is rgba16f or rgba32f,
// since storage images need their format in the shader (lavapipe lacks
// shaderStorageImage{Read,Write}WithoutFormat).
// Single scattering S1(r, mu, mu_s, nu) for Rayleigh and Mie, without the phase
// functions (the renderer applies them, so the tables stay smooth in nu).
// Reads the transmittance table; writes the two single-scattering tables.
// Along the ray, each segment integrates the whole integrand (scatterer density x
// transmittance to the viewer x transmittance to the sun) with the log-linear rule:
// exact where the integrand decays exponentially along the segment. At twilight
// the sun's transmittance changes by orders of magnitude within one segment, and
// the former trapezoid rule on the transmittance product (convex in d) over 50
// uniform segments read 5-50 % high there (single_scattering_test.cpp).
// LutSettings::single_segments segments (default 300, see lut_settings.hpp), half
// uniform and half crowded towards the ray's lowest point.
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
#include "atmosphere/atmosphere_common.glsl"
#include "atmosphere/ray_nodes.glsl"  // node spacing (0.25 uniform at 50 segments hurt twilight Rayleigh)
layout(set = 0, binding = ATMOSPHERE_SINGLE_SCATTERING_BINDING_TRANSMITTANCE) uniform sampler2D transmittance;
layout(set = 0, binding = ATMOSPHERE_SINGLE_SCATTERING_BINDING_RAYLEIGH, TABLE_FORMAT) uniform writeonly image3D out_rayleigh;
layout(set = 0, binding = ATMOSPHERE_SINGLE_SCATTERING_BINDING_MIE, TABLE_FORMAT) uniform writeonly image3D out_mie;


void main() {
  uvec4 size = pc.target_size;
  int segments = int(pc.params.w);
  uvec3 texel;
  if (!texel_in_table(size, texel)) return;
  float r, mu, mu_s, nu;
  bool ground;
  scattering_parameters(size, texel, r, mu, mu_s, nu, ground);
  // Nodes crowd quadratically towards the ray's lowest point (the start of upward
  // rays, the tangent point of rays that dip, the end of ground rays), where the
  // dense air is: the Mie integrand of a long ground ray lives in its last km.
  RayNodes nodes = ray_nodes(r, mu, distance_to_nearest_boundary(r, mu, ground), segments);
  float length_to_boundary = nodes.length_to_boundary;
  float d_prev = 0.0;
  float inv_hr = atmosphere.rayleigh_scattering.w, inv_hm = atmosphere.mie_scattering.w;
  vec3 rayleigh = vec3(0.0), mie = vec3(0.0), f_r0 = vec3(0.0), f_m0 = vec3(0.0);
  vec3 f_r_start = vec3(0.0), f_m_start = vec3(0.0);
  for (int i = 0; i <= segments; ++i) {
    float d = ray_node_distance(nodes, i);
    float step = d - d_prev;
    d_prev = d;
    float r_d = clamp_radius(radius_after(r, mu, d));
    float h1 = altitude_after(r, mu, d);
    float mu_s_d = clamp_cosine((r * mu_s + d * nu) / r_d);
    vec3 g1 = transmittance_segment(transmittance, r, mu, d, ground) * transmittance_to_sun(transmittance, r_d, mu_s_d);
    vec3 f_r1 = g1 * exp(-h1 * inv_hr), f_m1 = g1 * exp(-h1 * inv_hm);
    if (i > 0) {
      rayleigh += log_linear_integral(f_r0, f_r1, step);
      mie += log_linear_integral(f_m0, f_m1, step);
    } else {
      f_r_start = f_r1;
      f_m_start = f_m1;
    }
    f_r0 = f_r1;
    f_m0 = f_m1;
  }
  // Rays are stored divided by ray_length_scale (lookups.glsl); at the ground
  // or the top (zero length) the limit is the integrand at the start.
  float scale = length_scale(length_to_boundary, ground);
  rayleigh = scale > 0.0 ? rayleigh / scale : f_r_start / length_scale_slope_at_zero(ground);
  mie = scale > 0.0 ? mie / scale : f_m_start / length_scale_slope_at_zero(ground);
  vec3 sun = atmosphere.solar_irradiance.rgb;
  imageStore(out_rayleigh, ivec3(texel), vec4(encode_table(rayleigh * sun * atmosphere.rayleigh_scattering.rgb, ground), 1.0));
  // The Mie table's sky rows are further divided by the Mie density at the ray's lowest point (mie_log_offset).
  vec3 mie_stored = encode_table(mie * sun * atmosphere.mie_scattering.rgb, ground) + mie_log_offset(r, mu, ground);
  imageStore(out_mie, ivec3(texel), vec4(mie_stored, 1.0));
}
