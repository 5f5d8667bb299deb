#version 460
// inferred material pass, atmosphere lighting variant (the body is transparency/inferred_material.glsl).
#extension GL_GOOGLE_include_directive : require
#define TRANSPARENCY_ATMOSPHERE
#include "transparency/inferred_material.glsl"
