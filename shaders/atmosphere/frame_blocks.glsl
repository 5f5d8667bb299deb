// The per-frame atmosphere blocks of a fragment shader: `lighting`
// (AtmosphericLightingUniforms) and `atmosphere` (AtmosphereUniforms), bound
// as read-only STORAGE buffers, not uniform buffers. Define
// ATMOSPHERE_LIGHTING_BINDING and ATMOSPHERE_UNIFORMS_BINDING (set 0) first.
//
// Why not uniform buffers: lavapipe (Mesa 22.3) "inlines uniforms". A shader
// whose `if` depends only on UBO values (atmosphere_enter's
// length(lighting.camera_km) <= atmosphere.radii.y) is re-cloned, has the
// values inlined and is recompiled by LLVM at the next draw after every
// UBO descriptor push or push constant update, with no cache by value and
// without freeing the previous shader: ~35 ms and ~0.2 MB per transparent
// draw (docs/lavapipe.md). lavapipe never inlines storage buffer loads.
// Both structs are vec4/uvec4 only, so std430 lays them out as std140 did.
// The C++ side binds them with passes/atmosphere/frame_blocks.hpp.
#ifndef SKYGLASS_ATMOSPHERE_FRAME_BLOCKS_GLSL
#define SKYGLASS_ATMOSPHERE_FRAME_BLOCKS_GLSL

#include "shared/atmosphere_types.h"
#include "shared/lighting_types.h"

layout(std430, set = 0, binding = ATMOSPHERE_LIGHTING_BINDING) readonly buffer Lighting {
  AtmosphericLightingUniforms lighting;
};
layout(std430, set = 0, binding = ATMOSPHERE_UNIFORMS_BINDING) readonly buffer AtmosphereBlock {
  AtmosphereUniforms atmosphere;
};

#endif
