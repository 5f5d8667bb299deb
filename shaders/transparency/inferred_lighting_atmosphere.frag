#version 460
// inferred lighting pass, atmosphere lighting variant (the body is transparency/inferred_lighting.glsl).
#extension GL_GOOGLE_include_directive : require
#define TRANSPARENCY_ATMOSPHERE
#include "transparency/inferred_lighting.glsl"
