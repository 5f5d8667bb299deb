#version 460
// Adaptive orders: how much did the order just added change the scattering table?
// Two dispatches over the packed 4D table (params.x selects which):
//   0: result[0..2] = the largest value of each channel of the accumulated table;
//   1: result[3..5] = max over texels of (delta_k / rayleigh_phase) / max(table, floor)
//      per channel, floor = 1e-3 of the channel's largest value (from dispatch 0), so
//      texels deep in the earth's shadow, where the table is ~0, count by absolute
//      size instead of dividing by nothing (the same floor as the accuracy tests).
// Non-negative floats order like their bit patterns, so atomicMax on uint works.
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
#include "atmosphere/atmosphere_common.glsl"
layout(set = 0, binding = ATMOSPHERE_ORDER_CONTRIBUTION_BINDING_DELTA) uniform sampler3D delta;       // order k's delta_multiple (with phase)
layout(set = 0, binding = ATMOSPHERE_ORDER_CONTRIBUTION_BINDING_SCATTERING) uniform sampler3D scattering;  // single Rayleigh + orders 2..k / Rayleigh phase
layout(std430, set = 0, binding = ATMOSPHERE_ORDER_CONTRIBUTION_BINDING_RESULT) buffer Result { uint result[8]; };

const float k_relative_floor = 1e-3;
shared uint group_max[3];

void main() {
  if (gl_LocalInvocationIndex < 3u) group_max[gl_LocalInvocationIndex] = 0u;
  barrier();
  uvec4 size = pc.target_size;
  uvec3 texel;
  if (texel_in_table(size, texel)) {
    bool ground_half = texel.y < size.y / 2u;  // the tables' ground-ray rows are linear
    vec3 table = decode_table(texelFetch(scattering, ivec3(texel), 0).rgb, ground_half);
    vec3 value = table;
    if (pc.params.x == 1u) {
      float r, mu, mu_s, nu;
      bool ground;
      scattering_parameters(size, texel, r, mu, mu_s, nu, ground);
      vec3 added = decode_table(texelFetch(delta, ivec3(texel), 0).rgb, ground) / rayleigh_phase(nu);
      vec3 floor_value = k_relative_floor * vec3(uintBitsToFloat(result[0]), uintBitsToFloat(result[1]),
                                                 uintBitsToFloat(result[2]));
      value = added / max(max(table, floor_value), vec3(1e-30));
    }
    for (int c = 0; c < 3; ++c) atomicMax(group_max[c], floatBitsToUint(value[c]));
  }
  barrier();
  if (gl_LocalInvocationIndex < 3u) {
    uint base = pc.params.x == 1u ? 3u : 0u;
    atomicMax(result[base + gl_LocalInvocationIndex], group_max[gl_LocalInvocationIndex]);
  }
}
