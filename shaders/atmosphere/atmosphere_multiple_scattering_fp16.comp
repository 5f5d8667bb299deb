#version 460
// fp16 tables variant of multiple_scattering.glsl.
#extension GL_GOOGLE_include_directive : require
#define TABLE_FORMAT rgba16f
#include "atmosphere/multiple_scattering.glsl"
