// Packing of the linked-list node's last word (shared/transparency_types.h).
#ifndef SKYGLASS_LIST_PACKING_GLSL
#define SKYGLASS_LIST_PACKING_GLSL

// Node word w: fp16 blue (low half), unorm16 transmittance (high half).
uint pack_blue_transmittance(float blue, float transmittance) {
  return (packHalf2x16(vec2(blue, 0.0)) & 0xffffu) | (packUnorm2x16(vec2(0.0, transmittance)) & 0xffff0000u);
}
vec2 unpack_blue_transmittance(uint w) { return vec2(unpackHalf2x16(w).x, unpackUnorm2x16(w).y); }

#endif
