#version 460
// inferred gbuffer pass, atmosphere lighting, fast sky path variant (the body is
// transparency/inferred_gbuffer.glsl). The froxels are bound, but this pass does not
// fog: the inferred lighting pass applies aerial perspective with the full tables.
#extension GL_GOOGLE_include_directive : require
#define TRANSPARENCY_ATMOSPHERE
#define ATMOSPHERE_FAST_SKY
#include "transparency/inferred_gbuffer.glsl"
