#version 460
// inferred G-buffer, plain lighting variant (the body is transparency/inferred_gbuffer.glsl).
#extension GL_GOOGLE_include_directive : require
#include "transparency/inferred_gbuffer.glsl"
