#version 460
// forward, plain lighting variant (the body is transparency/transparent_forward.glsl).
#extension GL_GOOGLE_include_directive : require
#include "transparency/transparent_forward.glsl"
