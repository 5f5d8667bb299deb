#version 460
// wboit_accumulate, plain lighting variant (the body is transparency/transparent_wboit_accumulate.glsl).
#extension GL_GOOGLE_include_directive : require
#include "transparency/transparent_wboit_accumulate.glsl"
