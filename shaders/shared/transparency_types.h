// Structs of the linked-list (A-buffer) transparency shared by C++ and GLSL
// (same conventions as gpu_types.h: uvec4 members only, so std140, std430 and
// C++ agree). The node layout is here too, so the host sizes the pool with the
// stride the shader indexes it with (public samples allocate with a smaller
// host sizeof and write past the end).
#ifndef SKYGLASS_TRANSPARENCY_TYPES_H
#define SKYGLASS_TRANSPARENCY_TYPES_H

// Uniforms of the list passes (binding LIST_INSERT_BINDING_UNIFORMS of the insert pass, 0 of the resolve).
struct ListUniforms {
  uvec4 pool;    // xy: node pool device address (lo, hi); z: capacity in nodes; w: image width
  uvec4 params;  // x: image height; y: K entries sorted per walk; z: 1 = fp32 nodes; w: R walks before the tail merge
};

// Counters (storage buffer, zeroed each frame; read by the host after it).
#define LIST_COUNTER_ALLOCATED 0  // fragments that asked for a node (may exceed the capacity)
#define LIST_COUNTER_MERGED 1     // fragments beyond K nearest, merged into the tail
#define LIST_COUNTER_COUNT 4

// Occupied pixels (storage buffer): the insert pass appends a pixel the first
// time a fragment lands on it, and the resolve dispatches over that list only.
// Header (cleared each frame to {0, 1, 1, 0}): x, y, z a VkDispatchIndirectCommand
// whose x counts LIST_OCCUPIED_GROUP-invocation workgroups, w the number of
// pixels; then one pixel index (y * width + x) per occupied pixel.
#define LIST_OCCUPIED_GROUP 64
#define LIST_OCCUPIED_HEADER_WORDS 4

// Node of the linked list (16 bytes): next index, distance (float bits),
// premultiplied fogged colour as fp16 and transmittance (1 - alpha) as unorm16:
//   x next (0xffffffff ends a list), y floatBitsToUint(distance_m),
//   z packHalf2x16(alpha*c.r, alpha*c.g), w low half fp16 alpha*c.b, high half unorm16 1 - alpha
// (unorm16 keeps 1 - alpha to 8e-6: an fp16 0.95 is 2e-4 off, which 64 layers compound to 1 %).
#define LIST_NODE_BYTES 16
// Node of the reference list (32 bytes): the same first uvec4 (its z/w keep the
// fp16-packed colour as the tie-break key, so both lists sort alike), then the
// fp32 colour and transmittance as float bits.
#define LIST_NODE_FP32_BYTES 32
#define LIST_END 0xffffffffu

// Inferred lighting (Kircher & Lawrance 2009). Stipple slots of a 2x2 quad of
// the lighting-resolution G-buffer: slot s owns the texel at offset
// INFERRED_SLOT_OFFSET(s) of every quad; offset (0, 0) is the opaque's in the
// paper (here the opaque keeps its own full-resolution lighting).
#define INFERRED_SLOTS 3
#define INFERRED_SLOT_OFFSET(s) ivec2(((s) + 1) & 1, ((s) + 1) >> 1)
// DSF id of a G-buffer texel: (draw index + 1) << INFERRED_GROUP_BITS | normal group; 0 = empty.
#define INFERRED_GROUP_BITS 3
// Counters (storage buffer, zeroed each frame; the host sums them after it):
// INFERRED_COUNTER_LANES copies of each, fragments add to the copy of their
// pixel's lane, so the atomics of neighbouring fragments do not contend for one word.
#define INFERRED_COUNTER_LANES 64
#define INFERRED_COUNTER_FRAGMENTS 0  // visible transparent fragments of the material pass
#define INFERRED_COUNTER_LOST 1       // of those, dropped: no texel of their surface in their slot
#define INFERRED_COUNTER_BORROWED 2   // of those, lit from the wider search window (an edge or overlap)
#define INFERRED_COUNTER_COUNT 4

#endif
