// The DSF (discontinuity-sensitive filtering) key of the inferred technique's
// G-buffer texels, written by the G-buffer pass and matched by the material
// pass: (draw index + 1, normal group) and the distance to the camera.
#ifndef SKYGLASS_INFERRED_DSF_GLSL
#define SKYGLASS_INFERRED_DSF_GLSL

#include "shared/transparency_types.h"

// The normal group: the octant of the shading normal (the paper's 8-bit group, in 3 bits).
uint inferred_normal_group(vec3 n) {
  return (n.x < 0.0 ? 1u : 0u) | (n.y < 0.0 ? 2u : 0u) | (n.z < 0.0 ? 4u : 0u);
}

uint inferred_object(uint draw_index) { return draw_index + 1u; }

uint inferred_id(uint draw_index, vec3 n) {
  return (inferred_object(draw_index) << INFERRED_GROUP_BITS) | inferred_normal_group(n);
}

#endif
