#version 460
// The irradiance counterpart of atmosphere_spectral_projection.comp: adds one band's sky
// irradiance table (RGBA32F, linear), projected onto the channels, to the output
// (which holds the partial sums, negative ones included, until the last band
// clamps it: flags.y).
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
#include "shared/atmosphere_types.h"
layout(std140, set = 0, binding = ATMOSPHERE_NODE_BINDING_UNIFORMS) uniform AtmosphereBlock { AtmosphereUniforms atmosphere; };
layout(push_constant) uniform Push { uvec4 size; vec4 weights[3]; uvec4 flags; } projection;
layout(set = 0, binding = ATMOSPHERE_SPECTRAL_IRRADIANCE_BINDING_BAND_IRRADIANCE, rgba32f) uniform readonly image2D band_irradiance;
layout(set = 0, binding = ATMOSPHERE_SPECTRAL_IRRADIANCE_BINDING_IRRADIANCE, rgba32f) uniform image2D irradiance;

void main() {
  uvec2 texel = gl_GlobalInvocationID.xy;
  if (texel.x >= projection.size.x || texel.y >= projection.size.y) return;
  ivec2 t = ivec2(texel);
  vec3 band = imageLoad(band_irradiance, t).rgb;
  vec3 e = vec3(dot(projection.weights[0].xyz, band), dot(projection.weights[1].xyz, band),
                dot(projection.weights[2].xyz, band));
  if (projection.flags.x == 0u) e += imageLoad(irradiance, t).rgb;
  imageStore(irradiance, t, vec4(projection.flags.y == 1u ? max(e, vec3(0.0)) : e, 1.0));
}
