#version 460
// spectral_projection.glsl, accumulate step, fp32 tables.
#extension GL_GOOGLE_include_directive : require
#define TABLE_FORMAT rgba32f
// (partial sums only)
#include "atmosphere/spectral_projection.glsl"
