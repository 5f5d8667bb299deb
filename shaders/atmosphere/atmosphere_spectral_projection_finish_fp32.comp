#version 460
// spectral_projection.glsl, finish step, fp32 tables.
#extension GL_GOOGLE_include_directive : require
#define TABLE_FORMAT rgba32f
#define FINISH
#include "atmosphere/spectral_projection.glsl"
