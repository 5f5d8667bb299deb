// Declarations every atmosphere compute shader shares: the uniform block at
// binding 0 and the precompute push constants.
#ifndef SKYGLASS_ATMOSPHERE_COMMON_GLSL
#define SKYGLASS_ATMOSPHERE_COMMON_GLSL
#extension GL_GOOGLE_include_directive : require
#include "shared/atmosphere_types.h"
#include "shared/bindings.h"

layout(std140, set = 0, binding = ATMOSPHERE_NODE_BINDING_UNIFORMS) uniform AtmosphereBlock { AtmosphereUniforms atmosphere; };
layout(push_constant) uniform Push { AtmospherePrecomputeConstants pc; };

#include "atmosphere/lookups.glsl"

// 3D texel of a packed 4D table, or false when outside it (partial workgroups).
bool texel_in_table(uvec4 size, out uvec3 texel) {
  texel = gl_GlobalInvocationID;
  return texel.x < size.z * size.w && texel.y < size.y && texel.z < size.x;
}
#endif
