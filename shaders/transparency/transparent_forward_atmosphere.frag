#version 460
// forward, atmosphere lighting variant (the body is transparency/transparent_forward.glsl).
#extension GL_GOOGLE_include_directive : require
#define TRANSPARENCY_ATMOSPHERE
#include "transparency/transparent_forward.glsl"
