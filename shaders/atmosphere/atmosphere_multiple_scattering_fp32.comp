#version 460
// fp32 tables variant of multiple_scattering.glsl.
#extension GL_GOOGLE_include_directive : require
#define TABLE_FORMAT rgba32f
#include "atmosphere/multiple_scattering.glsl"
