#version 460
// Deferred atmospheric lighting, full sky path (the body is atmospheric_lighting.glsl).
#extension GL_GOOGLE_include_directive : require
#include "atmospheric_lighting.glsl"
