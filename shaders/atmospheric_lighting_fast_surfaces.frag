#version 460
// Deferred atmospheric lighting, fast sky path, the surface pixels (G-buffer depth < 1),
// drawn with the depth test GREATER against a fragment depth of 1
// (the body is atmospheric_lighting.glsl; passes/atmospheric_lighting_pass.cpp).
#extension GL_GOOGLE_include_directive : require
#define ATMOSPHERE_FAST_SKY
#define ATMOSPHERE_LIGHTING_SURFACES
#include "atmospheric_lighting.glsl"
