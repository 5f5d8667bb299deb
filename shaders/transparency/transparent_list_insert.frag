#version 460
// Linked-list (A-buffer) insertion, Yang et al. 2010: every visible transparent
// fragment takes a node from a global counter and pushes itself onto its
// pixel's list with an atomic exchange of the head. Nothing is drawn; the
// resolve sorts and composites. A fragment whose index is past the capacity
// writes nothing (the pool is never overrun) but is still counted, so the host
// sees the shortfall and re-renders into a larger pool.
// LIST_NODES_FP32 selects the reference technique's 32-byte fp32 nodes.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "transparency/transparent_surface.glsl"
#include "shared/transparency_types.h"
#include "transparency/list_packing.glsl"

layout(early_fragment_tests) in;

layout(std140, set = 0, binding = LIST_INSERT_BINDING_UNIFORMS) uniform ListBlock { ListUniforms list; };
layout(std430, set = 0, binding = LIST_INSERT_BINDING_HEADS) buffer Heads { uint heads[]; };
layout(std430, set = 0, binding = LIST_INSERT_BINDING_COUNTERS) buffer Counters { uint counters[]; };
// The pixels with at least one node (transparency_types.h).
layout(std430, set = 0, binding = LIST_INSERT_BINDING_OCCUPIED) buffer Occupied {
  uvec4 occupied_header;  // x workgroups of the resolve dispatch, y = z = 1, w pixels
  uint occupied_pixels[];
};
layout(buffer_reference, std430, buffer_reference_align = 16) writeonly buffer NodePool { uvec4 nodes[]; };

void main() {
  TransparentFragment f = shade_transparent_fragment();
  if (!f.visible) return;
  uint index = atomicAdd(counters[LIST_COUNTER_ALLOCATED], 1u);
  if (index >= list.pool.z) return;
  uvec2 pixel = uvec2(gl_FragCoord.xy);
  uint pixel_index = pixel.y * list.pool.w + pixel.x;
  uint next = atomicExchange(heads[pixel_index], index);
  if (next == LIST_END) {  // this pixel's first node: it joins the resolve's dispatch
    uint slot = atomicAdd(occupied_header.w, 1u);
    occupied_pixels[slot] = pixel_index;
    // Slot 64 g starts workgroup g, so x ends as ceil(pixels / 64).
    if (slot % LIST_OCCUPIED_GROUP == 0u) atomicAdd(occupied_header.x, 1u);
  }
  // fp16 range: HDR beyond 65504 (a sun glint) is clamped rather than turned into inf.
  vec3 c = min(f.premultiplied.rgb, vec3(65504.0));
  float t = 1.0 - f.premultiplied.a;
  uvec4 node = uvec4(next, floatBitsToUint(f.distance_m), packHalf2x16(c.rg), pack_blue_transmittance(c.b, t));
  NodePool pool = NodePool(list.pool.xy);
#ifdef LIST_NODES_FP32
  pool.nodes[2u * index] = node;
  pool.nodes[2u * index + 1u] = uvec4(floatBitsToUint(f.premultiplied.rgb), floatBitsToUint(t));
#else
  pool.nodes[index] = node;
#endif
}
