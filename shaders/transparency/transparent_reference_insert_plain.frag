#version 460
// reference_insert, plain lighting variant (the body is transparency/transparent_list_insert.glsl).
#extension GL_GOOGLE_include_directive : require
#define LIST_NODES_FP32
#include "transparency/transparent_list_insert.glsl"
