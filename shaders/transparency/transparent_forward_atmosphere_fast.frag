#version 460
// forward, atmosphere lighting, fast sky path variant (the body is transparency/transparent_forward.glsl).
#extension GL_GOOGLE_include_directive : require
#define TRANSPARENCY_ATMOSPHERE
#define ATMOSPHERE_FAST_SKY
#include "transparency/transparent_forward.glsl"
