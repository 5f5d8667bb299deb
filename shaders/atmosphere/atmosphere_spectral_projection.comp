#version 460
// Compiled four times (shaders/CMakeLists.txt): TABLE_FORMAT rgba16f or rgba32f,
// with FINISH for the last band or without it (partial sums only). Adds one band's
// scattering and single-Mie tables, projected onto the renderer's three channels,
// to a running sum (LutSettings::wavelengths > 3; engine/atmosphere/spectrum.hpp).
// The sum is linear RGBA32F, since the projection has negative weights and a
// partial sum may go below zero (the blue bands' share of the red channel); the
// last band writes the output tables instead, clamped at zero and encoded (sky-ray
// rows as logarithms, lookups.glsl).
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
#include "shared/atmosphere_types.h"
layout(std140, set = 0, binding = ATMOSPHERE_NODE_BINDING_UNIFORMS) uniform AtmosphereBlock { AtmosphereUniforms atmosphere; };
// size: the 4D table (r, mu, mu_s, nu); weights[c].xyz: channel c's weight of
// each of the band's three wavelengths; flags.x: 1 = first band (no sum to add).
layout(push_constant) uniform Push { uvec4 size; vec4 weights[3]; uvec4 flags; } projection;
#include "atmosphere/lookups.glsl"
layout(set = 0, binding = ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_BAND_SCATTERING, TABLE_FORMAT) uniform readonly image3D band_scattering;
layout(set = 0, binding = ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_BAND_SINGLE_MIE, TABLE_FORMAT) uniform readonly image3D band_single_mie;
layout(set = 0, binding = ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_SUM_SCATTERING, rgba32f) uniform image3D sum_scattering;
layout(set = 0, binding = ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_SUM_SINGLE_MIE, rgba32f) uniform image3D sum_single_mie;
#ifdef FINISH
layout(set = 0, binding = ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_SCATTERING, TABLE_FORMAT) uniform writeonly image3D scattering;
layout(set = 0, binding = ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_SINGLE_MIE, TABLE_FORMAT) uniform writeonly image3D single_mie;
#endif

vec3 project(vec3 band) {
  return vec3(dot(projection.weights[0].xyz, band), dot(projection.weights[1].xyz, band),
              dot(projection.weights[2].xyz, band));
}

void main() {
  uvec4 size = projection.size;
  uvec3 texel = gl_GlobalInvocationID;
  if (texel.x >= size.z * size.w || texel.y >= size.y || texel.z >= size.x) return;
  ivec3 t = ivec3(texel);
  float r, mu, mu_s, nu;
  bool ground;  // ground-ray rows are linear
  scattering_parameters(size, texel, r, mu, mu_s, nu, ground);
  // Single Mie's sky rows carry the density offset (lookups.glsl, mie_log_offset):
  // the sum is kept of the values themselves.
  float mie_offset = mie_log_offset(r, mu, ground);
  vec3 s = project(decode_table(imageLoad(band_scattering, t).rgb, ground));
  vec3 m = project(decode_table(imageLoad(band_single_mie, t).rgb - mie_offset, ground));
  if (projection.flags.x == 0u) {
    s += imageLoad(sum_scattering, t).rgb;
    m += imageLoad(sum_single_mie, t).rgb;
  }
#ifdef FINISH
  imageStore(scattering, t, vec4(encode_table(max(s, vec3(0.0)), ground), 1.0));
  imageStore(single_mie, t, vec4(encode_table(max(m, vec3(0.0)), ground) + mie_offset, 1.0));
#else
  imageStore(sum_scattering, t, vec4(s, 1.0));
  imageStore(sum_single_mie, t, vec4(m, 1.0));
#endif
}
