// Reading the linked lists the insert pass built (transparent_list_insert.frag).
// Bindings of the resolve passes (compute, set 0, LIST_RESOLVE_BINDING_*): the
// ListUniforms, heads, counters, the lit opaque radiance (rgba32f storage image),
// composited in place, and the occupied pixels the insert pass listed: the
// dispatch covers those only (on a
// CPU rasterizer a full-screen pass paid every walk's straight-line code for every
// empty pixel: 319 of 695 ms of a 1080p frame with 27k fragments).
#ifndef SKYGLASS_LIST_NODES_GLSL
#define SKYGLASS_LIST_NODES_GLSL

#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "shared/bindings.h"
#include "shared/transparency_types.h"
#include "transparency/list_packing.glsl"

layout(std140, set = 0, binding = LIST_RESOLVE_BINDING_UNIFORMS) uniform ListBlock { ListUniforms list; };
layout(std430, set = 0, binding = LIST_RESOLVE_BINDING_HEADS) readonly buffer Heads { uint heads[]; };
layout(std430, set = 0, binding = LIST_RESOLVE_BINDING_COUNTERS) buffer Counters { uint counters[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer NodePool { uvec4 nodes[]; };

layout(set = 0, binding = LIST_RESOLVE_BINDING_RADIANCE, rgba32f) uniform image2D radiance;
layout(std430, set = 0, binding = LIST_RESOLVE_BINDING_OCCUPIED) readonly buffer Occupied {
  uvec4 occupied_header;  // w: pixels listed
  uint occupied_pixels[];
};

layout(local_size_x = LIST_OCCUPIED_GROUP) in;

// The sort order of every list technique: distance, then the packed fp16
// colour and transmittance bits. It is a total order on distinct fragments, so
// ties in depth (coplanar panes, duplicated decals) resolve the same way for any
// draw order and any arrival order of the atomics: output is bit-identical.
bool key_less(uvec3 a, uvec3 b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

// The occupied pixel of this invocation; false past the end of the list.
bool list_pixel(out uvec2 pixel) {
  uint i = gl_GlobalInvocationID.x;
  if (i >= occupied_header.w) return false;
  uint p = occupied_pixels[i];
  pixel = uvec2(p % list.pool.w, p / list.pool.w);
  return true;
}

uint list_head(uvec2 pixel) { return heads[pixel.y * list.pool.w + pixel.x]; }

// The layers' colour C and transmittance T over the opaque radiance: dst = C + T * dst.
void composite_over_opaque(uvec2 pixel, vec3 color, float transmittance) {
  vec4 dst = imageLoad(radiance, ivec2(pixel));
  imageStore(radiance, ivec2(pixel), vec4(color + transmittance * dst.rgb, dst.a));
}

#endif
