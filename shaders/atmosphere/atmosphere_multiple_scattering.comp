#version 460
// Compiled twice (shaders/CMakeLists.txt): TABLE_FORMAT is rgba16f or rgba32f,
// since storage images need their format in the shader (lavapipe lacks
// shaderStorageImage{Read,Write}WithoutFormat).
// Multiple scattering of order k: the density J_k integrated along each ray
// (log-linear rule over LutSettings::multiple_segments segments, default 50, crowded
// towards the ray's lowest point, attenuated by the transmittance from the ray's origin). Writes the order's delta (with phase, the input of order k+1)
// and adds delta / rayleigh_phase(nu) to the scattering table; order 2 starts
// the table from single Rayleigh, so that a skipped single-scattering node never
// leaves a stale sum behind.
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
#include "atmosphere/atmosphere_common.glsl"
#include "atmosphere/ray_nodes.glsl"
layout(set = 0, binding = ATMOSPHERE_MULTIPLE_SCATTERING_BINDING_TRANSMITTANCE) uniform sampler2D transmittance;
layout(set = 0, binding = ATMOSPHERE_MULTIPLE_SCATTERING_BINDING_DENSITY) uniform sampler3D density;
layout(set = 0, binding = ATMOSPHERE_MULTIPLE_SCATTERING_BINDING_DELTA, rgba32f) uniform writeonly image3D out_delta;
layout(set = 0, binding = ATMOSPHERE_MULTIPLE_SCATTERING_BINDING_SCATTERING, TABLE_FORMAT) uniform image3D scattering;       // read-write accumulation
layout(set = 0, binding = ATMOSPHERE_MULTIPLE_SCATTERING_BINDING_SINGLE_RAYLEIGH, TABLE_FORMAT) uniform readonly image3D single_rayleigh;  // order 2 only


void main() {
  uvec4 size = pc.target_size;
  int segments = int(pc.params.w);
  uvec3 texel;
  if (!texel_in_table(size, texel)) return;
  float r, mu, mu_s, nu;
  bool ground;
  scattering_parameters(size, texel, r, mu, mu_s, nu, ground);
  // Nodes crowd towards the ray's lowest point and each segment takes the
  // log-linear rule (lookups.glsl): in haze the transmittance from the origin
  // falls by orders of magnitude along a long ray, and the former trapezoid over
  // 50 uniform segments read the village's 30 km visibility sky 7 % high on average
  // (30 % near the horizon) against a converged integration.
  RayNodes nodes = ray_nodes(r, mu, distance_to_nearest_boundary(r, mu, ground), segments);
  vec3 sum = vec3(0.0), f0 = vec3(0.0), f_start = vec3(0.0);
  float d_prev = 0.0;
  for (int i = 0; i <= segments; ++i) {
    float d = ray_node_distance(nodes, i);
    float r_d = clamp_radius(radius_after(r, mu, d));
    float mu_d = clamp_cosine((r * mu + d) / r_d);
    float mu_s_d = clamp_cosine((r * mu_s + d * nu) / r_d);
    vec3 j = scattering_lookup(density, pc.source_size, r_d, mu_d, mu_s_d, nu, ground);
    vec3 f1 = j * transmittance_segment(transmittance, r, mu, d, ground);
    if (i > 0) sum += log_linear_integral(f0, f1, d - d_prev);
    else f_start = f1;
    f0 = f1;
    d_prev = d;
  }
  // Rays are stored divided by ray_length_scale (lookups.glsl); at the ground or
  // the top (zero length) the limit, from the integrand at the start.
  float length_to_boundary = nodes.length_to_boundary;
  float scale = length_scale(length_to_boundary, ground);
  vec3 delta = scale > 0.0 ? sum / scale : f_start / length_scale_slope_at_zero(ground);
  imageStore(out_delta, ivec3(texel), vec4(encode_table(delta, ground), 1.0));
  vec3 base = pc.params.z == 1u ? imageLoad(single_rayleigh, ivec3(texel)).rgb : imageLoad(scattering, ivec3(texel)).rgb;
  imageStore(scattering, ivec3(texel), vec4(encode_table(decode_table(base, ground) + delta / rayleigh_phase(nu), ground), 1.0));
}
