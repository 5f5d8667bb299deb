#version 460
// inferred G-buffer, atmosphere lighting variant (the body is transparency/inferred_gbuffer.glsl).
#extension GL_GOOGLE_include_directive : require
#define TRANSPARENCY_ATMOSPHERE
#include "transparency/inferred_gbuffer.glsl"
