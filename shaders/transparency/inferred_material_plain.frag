#version 460
// inferred material pass, plain lighting variant (the body is transparency/inferred_material.glsl).
#extension GL_GOOGLE_include_directive : require
#include "transparency/inferred_material.glsl"
