#version 460
// list_insert, atmosphere lighting, fast sky path variant (the body is transparency/transparent_list_insert.glsl).
#extension GL_GOOGLE_include_directive : require
#define TRANSPARENCY_ATMOSPHERE
#define ATMOSPHERE_FAST_SKY
#include "transparency/transparent_list_insert.glsl"
