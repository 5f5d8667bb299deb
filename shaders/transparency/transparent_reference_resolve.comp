#version 460
// Reference resolve: the exact oracle. Lists are unbounded (the pool grows
// until every fragment fits), nodes hold fp32 colour, and the sort is complete:
// each walk scans the whole list for the smallest key above the previous one
// (selection by rounds, O(n^2) per pixel, no register limit), so nothing is
// merged or approximated. Identical fragments (same key and colour) are
// composited once per copy.
#extension GL_GOOGLE_include_directive : require
#include "transparency/list_nodes.glsl"

// Full order: the list key (as the linked-list technique sorts), then the fp32 colour bits.
bool full_less(uvec4 a0, uvec4 a1, uvec4 b0, uvec4 b1) {
  if (a0.yzw != b0.yzw) return key_less(a0.yzw, b0.yzw);
  if (a1.x != b1.x) return a1.x < b1.x;
  if (a1.y != b1.y) return a1.y < b1.y;
  if (a1.z != b1.z) return a1.z < b1.z;
  return a1.w < b1.w;
}

void main() {
  uvec2 pixel;
  if (!list_pixel(pixel)) return;
  uint head = list_head(pixel);
  if (head == LIST_END) return;
  NodePool pool = NodePool(list.pool.xy);

  vec3 color = vec3(0.0);
  float transmittance = 1.0;
  // Below every fragment's key: distances are > 0, so their float bits are > 0.
  uvec4 last0 = uvec4(0), last1 = uvec4(0);
  for (uint walk = 0u; walk < list.pool.z; ++walk) {
    uvec4 best0 = uvec4(0), best1 = uvec4(0);
    uint copies = 0u;
    uint index = head;
    for (uint steps = 0u; index != LIST_END && steps < list.pool.z; ++steps) {
      uvec4 a0 = pool.nodes[2u * index];
      uvec4 a1 = pool.nodes[2u * index + 1u];
      index = a0.x;
      if (!full_less(last0, last1, a0, a1)) continue;  // composited in an earlier walk
      if (copies == 0u || full_less(a0, a1, best0, best1)) {
        best0 = a0;
        best1 = a1;
        copies = 1u;
      } else if (a0.yzw == best0.yzw && a1 == best1) {
        copies++;
      }
    }
    if (copies == 0u) break;
    vec3 c = uintBitsToFloat(best1.xyz);
    float t = uintBitsToFloat(best1.w);
    for (uint k = 0u; k < copies; ++k) {
      color += transmittance * c;
      transmittance *= t;
    }
    last0 = best0;
    last1 = best1;
  }
  composite_over_opaque(pixel, color, transmittance);
}
