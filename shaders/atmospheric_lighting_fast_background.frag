#version 460
// Deferred atmospheric lighting, fast sky path, the background pixels (G-buffer depth 1),
// drawn with the depth test LESS_OR_EQUAL against a fragment depth of 1
// (the body is atmospheric_lighting.glsl; passes/atmospheric_lighting_pass.cpp).
#extension GL_GOOGLE_include_directive : require
#define ATMOSPHERE_FAST_SKY
#define ATMOSPHERE_LIGHTING_BACKGROUND
#include "atmospheric_lighting.glsl"
