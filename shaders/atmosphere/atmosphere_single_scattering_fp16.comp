#version 460
// fp16 tables variant of single_scattering.glsl.
#extension GL_GOOGLE_include_directive : require
#define TABLE_FORMAT rgba16f
#include "atmosphere/single_scattering.glsl"
