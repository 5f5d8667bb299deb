#version 460
// Deferred atmospheric lighting, fast sky path (the body is atmospheric_lighting.glsl).
#extension GL_GOOGLE_include_directive : require
#define ATMOSPHERE_FAST_SKY
#include "atmospheric_lighting.glsl"
