#version 460
// inferred lighting pass, plain lighting variant (the body is transparency/inferred_lighting.glsl).
#extension GL_GOOGLE_include_directive : require
#include "transparency/inferred_lighting.glsl"
