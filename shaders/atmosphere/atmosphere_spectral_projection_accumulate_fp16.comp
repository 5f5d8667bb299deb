#version 460
// spectral_projection.glsl, accumulate step, fp16 tables.
#extension GL_GOOGLE_include_directive : require
#define TABLE_FORMAT rgba16f
// (partial sums only)
#include "atmosphere/spectral_projection.glsl"
