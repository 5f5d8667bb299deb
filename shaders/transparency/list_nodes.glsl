// Reading the linked lists the insert pass built (transparent_list_insert.glsl).
// Bindings of the resolve passes (set 0): 0 ListUniforms, 1 heads, 2 counters.
#ifndef SKYGLASS_LIST_NODES_GLSL
#define SKYGLASS_LIST_NODES_GLSL

#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "shared/transparency_types.h"

layout(std140, set = 0, binding = 0) uniform ListBlock { ListUniforms list; };
layout(std430, set = 0, binding = 1) readonly buffer Heads { uint heads[]; };
layout(std430, set = 0, binding = 2) buffer Counters { uint counters[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer NodePool { uvec4 nodes[]; };

layout(location = 0) out vec4 out_radiance;  // blended: dst = src.rgb + dst * src.a

// The sort order of every list technique: distance, then the packed fp16
// colour and transmittance bits. It is a total order on distinct fragments, so
// ties in depth (coplanar panes, duplicated decals) resolve the same way for any
// draw order and any arrival order of the atomics: output is bit-identical.
bool key_less(uvec3 a, uvec3 b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

uint list_head() {
  uvec2 pixel = uvec2(gl_FragCoord.xy);
  return heads[pixel.y * list.pool.w + pixel.x];
}

#endif
