#version 460
// Linked-list resolve: sorts each pixel's fragments with a register array of K
// entries and composites them front to back, then blends the result over the
// lit opaque image (out = (C, T): dst = C + T * dst).
// Rounds: one walk of the list keeps the K nearest fragments not yet composited
// (keep-nearest, not keep-last-drawn); when more remain, the next walk keeps the
// next K, up to R rounds. So lists of up to K * R fragments (default 16 * 4 = 64)
// are sorted exactly, at one walk per K fragments; a list with <= K fragments
// costs one walk. Fragments beyond the K * R nearest are all behind the
// composited ones and merge into one tail layer with the order-independent
// blended average of McGuire & Bavoil with equal weights: coverage
// 1 - prod(1 - alpha_i) exactly, colour sum(alpha_i c_i) / sum(alpha_i). The
// tail's sums are 64-bit fixed point, so the merge is associative and the output
// stays bit-identical for any arrival order. Merged fragments are counted.
// Round boundaries compare (distance, colour bits, node index): the index only
// separates identical fragments, whose order cannot change the result.
#extension GL_GOOGLE_include_directive : require
#include "transparency/list_nodes.glsl"

layout(constant_id = 0) const uint K = 16;  // entries sorted per walk
layout(constant_id = 1) const uint R = 4;   // walks (rounds) before the tail merge

bool entry_less(uvec4 a, uvec4 b) {
  if (a.xyz != b.xyz) return key_less(a.xyz, b.xyz);
  return a.w < b.w;
}


// Fixed-point accumulation: v * scale must stay below 2^56 (24-bit mantissa, exact split).
void add_fixed(inout uvec2 sum, float v, float scale) {
  float x = max(v, 0.0) * scale;
  uint hi = uint(x * (1.0 / 4294967296.0));
  uint lo = uint(x - float(hi) * 4294967296.0);
  uint carry;
  sum.x = uaddCarry(sum.x, lo, carry);
  sum.y += hi + carry;
}
float fixed_value(uvec2 sum, float scale) { return (float(sum.y) * 4294967296.0 + float(sum.x)) / scale; }

const float k_color_scale = 65536.0;     // radiance resolution 1.5e-5
const float k_alpha_scale = 16777216.0;  // 2^24
const float k_depth_scale = 16777216.0;  // optical depth -log2(t), resolution 6e-8

struct Tail {
  uvec2 r, g, b, alpha, optical_depth;
  bool opaque;
  uint count;
};

void merge(inout Tail tail, uvec4 key) {
  vec2 rg = unpackHalf2x16(key.y);
  vec2 bt = unpackHalf2x16(key.z);
  add_fixed(tail.r, rg.x, k_color_scale);
  add_fixed(tail.g, rg.y, k_color_scale);
  add_fixed(tail.b, bt.x, k_color_scale);
  add_fixed(tail.alpha, 1.0 - bt.y, k_alpha_scale);
  if (bt.y <= 0.0) tail.opaque = true;
  else add_fixed(tail.optical_depth, -log2(bt.y), k_depth_scale);
  tail.count++;
}

void main() {
  uint head = list_head();
  if (head == LIST_END) discard;
  NodePool pool = NodePool(list.pool.xy);

  vec3 color = vec3(0.0);
  float transmittance = 1.0;
  uvec4 last = uvec4(0);  // the farthest entry composited so far
  bool started = false, remaining = true;
  for (uint round = 0u; round < R && remaining; ++round) {
    uvec4 kept[K];
    uint n = 0u;
    remaining = false;
    uint index = head;
    // A list is at most `capacity` long; the bound only guards against a corrupt pool.
    for (uint steps = 0u; index != LIST_END && steps < list.pool.z; ++steps) {
      uvec4 node = pool.nodes[index];
      uvec4 entry = uvec4(node.yzw, index);
      index = node.x;
      if (started && !entry_less(last, entry)) continue;  // composited in an earlier round
      uint j;
      if (n < K) {
        j = n++;
      } else {
        remaining = true;  // this entry or the one it evicts waits for the next round
        if (!entry_less(entry, kept[K - 1u])) continue;
        j = K - 1u;
      }
      for (; j > 0u && entry_less(entry, kept[j - 1u]); --j) kept[j] = kept[j - 1u];
      kept[j] = entry;
    }
    for (uint i = 0u; i < n; ++i) {
      vec2 rg = unpackHalf2x16(kept[i].y);
      vec2 bt = unpackHalf2x16(kept[i].z);
      color += transmittance * vec3(rg, bt.x);
      transmittance *= bt.y;
    }
    if (n > 0u) {
      last = kept[n - 1u];
      started = true;
    }
  }

  if (remaining) {
    // Past K * R: everything behind `last` merges into the tail.
    Tail tail = Tail(uvec2(0), uvec2(0), uvec2(0), uvec2(0), uvec2(0), false, 0u);
    uint index = head;
    for (uint steps = 0u; index != LIST_END && steps < list.pool.z; ++steps) {
      uvec4 node = pool.nodes[index];
      uvec4 entry = uvec4(node.yzw, index);
      index = node.x;
      if (entry_less(last, entry)) merge(tail, entry);
    }
    float alpha_sum = fixed_value(tail.alpha, k_alpha_scale);
    vec3 average = vec3(fixed_value(tail.r, k_color_scale), fixed_value(tail.g, k_color_scale),
                        fixed_value(tail.b, k_color_scale)) / max(alpha_sum, 1e-30);
    float tail_t = tail.opaque ? 0.0 : exp2(-fixed_value(tail.optical_depth, k_depth_scale));
    color += transmittance * average * (1.0 - tail_t);
    transmittance *= tail_t;
    atomicAdd(counters[LIST_COUNTER_MERGED], tail.count);
  }
  out_radiance = vec4(color, transmittance);
}
