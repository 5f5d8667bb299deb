#version 460
// Linked-list resolve with K = 32 sorted entries per walk (transparent_list_resolve.glsl).
#extension GL_GOOGLE_include_directive : require
#define LIST_DEPTH 32
#include "transparency/transparent_list_resolve.glsl"
