#version 460
// Irradiance of the sun alone on a horizontal surface, E_direct(r, mu_s): the
// input of the first ground bounce. The cosine factor averages over the part of
// the sun disc above the horizon.
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
layout(local_size_x = 8, local_size_y = 8) in;
#include "atmosphere/atmosphere_common.glsl"
layout(set = 0, binding = ATMOSPHERE_DIRECT_IRRADIANCE_BINDING_TRANSMITTANCE) uniform sampler2D transmittance;
layout(set = 0, binding = ATMOSPHERE_DIRECT_IRRADIANCE_BINDING_OUT, rgba32f) uniform writeonly image2D out_irradiance;

void main() {
  uvec2 texel = gl_GlobalInvocationID.xy;
  if (texel.x >= atmosphere.table_sizes.z || texel.y >= atmosphere.table_sizes.w) return;
  float r, mu_s;
  irradiance_r_mu_s(texel, r, mu_s);
  float alpha = atmosphere.solar_irradiance.w;
  float cosine = mu_s < -alpha ? 0.0 : (mu_s > alpha ? mu_s : (mu_s + alpha) * (mu_s + alpha) / (4.0 * alpha));
  vec3 e = atmosphere.solar_irradiance.rgb * transmittance_to_top(transmittance, r, mu_s) * cosine;
  imageStore(out_irradiance, ivec2(texel), vec4(e, 1.0));
}
