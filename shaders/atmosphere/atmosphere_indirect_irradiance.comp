#version 460
// Sky irradiance on a horizontal surface from scattering order k-1,
// E(r, mu_s) = integral over the upper hemisphere of L cos(theta), with 16 x 64
// directions. Writes the order's delta (lights the ground in the next density
// step) and adds it to the irradiance table (the first order starts it).
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
layout(local_size_x = 8, local_size_y = 8) in;
#include "atmosphere/atmosphere_common.glsl"
#include "atmosphere/incident_radiance.glsl"
layout(set = 0, binding = ATMOSPHERE_INDIRECT_IRRADIANCE_BINDING_SINGLE_RAYLEIGH) uniform sampler3D single_rayleigh;
layout(set = 0, binding = ATMOSPHERE_INDIRECT_IRRADIANCE_BINDING_SINGLE_MIE) uniform sampler3D single_mie;
layout(set = 0, binding = ATMOSPHERE_INDIRECT_IRRADIANCE_BINDING_MULTIPLE) uniform sampler3D previous_multiple;
layout(set = 0, binding = ATMOSPHERE_INDIRECT_IRRADIANCE_BINDING_DELTA, rgba32f) uniform writeonly image2D out_delta;
layout(set = 0, binding = ATMOSPHERE_INDIRECT_IRRADIANCE_BINDING_IRRADIANCE, rgba32f) uniform image2D irradiance;  // read-write accumulation

const uint k_theta = 16u, k_phi = 64u;

void main() {
  uvec2 texel = gl_GlobalInvocationID.xy;
  if (texel.x >= atmosphere.table_sizes.z || texel.y >= atmosphere.table_sizes.w) return;
  float r, mu_s;
  irradiance_r_mu_s(texel, r, mu_s);
  vec3 sun = vec3(safe_sqrt(1.0 - mu_s * mu_s), 0.0, mu_s);
  float d_theta = 0.5 * k_pi / float(k_theta), d_phi = 2.0 * k_pi / float(k_phi);
  uint previous_order = pc.params.x - 1u;
  vec3 e = vec3(0.0);
  for (uint l = 0u; l < k_theta; ++l) {
    float theta = (float(l) + 0.5) * d_theta;
    float cos_t = cos(theta), sin_t = sin(theta);
    for (uint m = 0u; m < k_phi; ++m) {
      float phi = (float(m) + 0.5) * d_phi;
      vec3 w = vec3(cos(phi) * sin_t, sin(phi) * sin_t, cos_t);
      vec3 l_in = incident_radiance(single_rayleigh, single_mie, previous_multiple, pc.source_size, previous_order, r,
                                    cos_t, mu_s, dot(w, sun), false);
      e += l_in * cos_t * sin_t;
    }
  }
  e *= d_theta * d_phi;
  imageStore(out_delta, ivec2(texel), vec4(e, 1.0));
  vec3 base = pc.params.z == 1u ? vec3(0.0) : imageLoad(irradiance, ivec2(texel)).rgb;
  imageStore(irradiance, ivec2(texel), vec4(base + e, 1.0));
}
