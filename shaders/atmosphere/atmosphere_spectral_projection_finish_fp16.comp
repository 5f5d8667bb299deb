#version 460
// spectral_projection.glsl, finish step, fp16 tables.
#extension GL_GOOGLE_include_directive : require
#define TABLE_FORMAT rgba16f
#define FINISH
#include "atmosphere/spectral_projection.glsl"
