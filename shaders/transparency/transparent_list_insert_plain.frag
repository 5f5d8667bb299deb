#version 460
// list_insert, plain lighting variant (the body is transparency/transparent_list_insert.glsl).
#extension GL_GOOGLE_include_directive : require
#include "transparency/transparent_list_insert.glsl"
