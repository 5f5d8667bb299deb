#version 460
// wboit_accumulate, atmosphere lighting, fast sky path variant (the body is transparency/transparent_wboit_accumulate.glsl).
#extension GL_GOOGLE_include_directive : require
#define TRANSPARENCY_ATMOSPHERE
#define ATMOSPHERE_FAST_SKY
#include "transparency/transparent_wboit_accumulate.glsl"
