#version 460
// Linked-list resolve, compiled with LIST_DEPTH = K = 8, 16 and 32 (shaders/CMakeLists.txt).
// Sorts each pixel's fragments in K registers and composites them front to
// back, then composites the result over the lit opaque image (dst = C + T * dst).
// Walks: one walk of the list keeps the K nearest fragments not yet composited
// (keep-nearest, not keep-last-drawn); when more remain, the next walk keeps the
// next K, up to R walks (a uniform). So lists of up to K * R fragments (default
// 16 * 4 = 64) are sorted exactly, at one walk per K fragments; a list with <= K
// fragments costs one walk. Fragments beyond the K * R nearest are all behind
// the composited ones and merge into one tail layer with the order-independent
// blended average of McGuire & Bavoil with equal weights: coverage
// 1 - prod(1 - alpha_i) exactly, colour sum(alpha_i c_i) / sum(alpha_i). The
// tail's sums are 64-bit fixed point, so the merge is associative and the output
// stays bit-identical for any arrival order. Merged fragments are counted.
// Walk boundaries compare (distance, colour bits, node index): the index only
// separates identical fragments, whose order cannot change the result.
//
// The K entries are named registers, not an array, and each fragment passes
// through them as a compare-exchange chain with no data-dependent control flow
// (no dynamically indexed local array, which CPU rasterizers spill to memory).
// This is a compute pass: as a fragment shader under llvmpipe 22.3, every list
// walk after the first stopped after one node.
#extension GL_GOOGLE_include_directive : require
#include "transparency/list_nodes.glsl"

#ifndef LIST_DEPTH
#error compile with -DLIST_DEPTH=8, 16 or 32 (shaders/CMakeLists.txt)
#endif

// Above every real entry: distance bits 0xffffffff are a NaN, never a distance.
const uvec4 k_empty = uvec4(0xffffffffu);

// Lexicographic a < b as arithmetic on the component comparisons: no branches.
bool entry_less(uvec4 a, uvec4 b) {
  uvec4 lt = uvec4(lessThan(a, b));
  uvec4 eq = uvec4(equal(a, b));
  return (lt.x | (eq.x & (lt.y | (eq.y & (lt.z | (eq.z & lt.w)))))) != 0u;
}

// Keeps the nearer of (slot, e) in the slot and passes the farther on in e.
void exchange(inout uvec4 slot, inout uvec4 e) {
  bool nearer = entry_less(e, slot);
  uvec4 kept = nearer ? e : slot;
  e = nearer ? slot : e;
  slot = kept;
}

void composite(uvec4 slot, inout vec3 color, inout float transmittance, inout uvec4 last) {
  bool used = slot != k_empty;
  vec2 rg = unpackHalf2x16(slot.y);
  vec2 bt = unpack_blue_transmittance(slot.z);
  color += used ? transmittance * vec3(rg, bt.x) : vec3(0.0);
  transmittance *= used ? bt.y : 1.0;
  last = used ? slot : last;
}

#define SLOTS8(F) F(s0) F(s1) F(s2) F(s3) F(s4) F(s5) F(s6) F(s7)
#define SLOTS16(F) SLOTS8(F) F(s8) F(s9) F(s10) F(s11) F(s12) F(s13) F(s14) F(s15)
#define SLOTS32(F) SLOTS16(F) F(s16) F(s17) F(s18) F(s19) F(s20) F(s21) F(s22) F(s23) \
  F(s24) F(s25) F(s26) F(s27) F(s28) F(s29) F(s30) F(s31)
#if LIST_DEPTH == 8
#define FOR_SLOTS SLOTS8
#elif LIST_DEPTH == 16
#define FOR_SLOTS SLOTS16
#elif LIST_DEPTH == 32
#define FOR_SLOTS SLOTS32
#else
#error LIST_DEPTH must be 8, 16 or 32
#endif
#define DECLARE_SLOT(s) uvec4 s = k_empty;
#define INSERT_SLOT(s) exchange(s, e);
#define COMPOSITE_SLOT(s) composite(s, color, transmittance, last);
#define DECLARE_SLOTS FOR_SLOTS(DECLARE_SLOT)
#define INSERT_INTO_SLOTS FOR_SLOTS(INSERT_SLOT)
#define COMPOSITE_SLOTS FOR_SLOTS(COMPOSITE_SLOT)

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
  vec2 bt = unpack_blue_transmittance(key.z);
  add_fixed(tail.r, rg.x, k_color_scale);
  add_fixed(tail.g, rg.y, k_color_scale);
  add_fixed(tail.b, bt.x, k_color_scale);
  add_fixed(tail.alpha, 1.0 - bt.y, k_alpha_scale);
  if (bt.y <= 0.0) tail.opaque = true;
  else add_fixed(tail.optical_depth, -log2(bt.y), k_depth_scale);
  tail.count++;
}

// One walk: keeps the K nearest entries after `last` in the slots, composites
// them, and returns whether more entries remain after them.
bool walk_list(uint head, NodePool pool, inout uvec4 last, inout vec3 color, inout float transmittance) {
  DECLARE_SLOTS
  uint overflow = 0u;
  uint index = head;
  // A list is at most `capacity` long; the bound only guards against a corrupt pool.
  for (uint steps = 0u; index != LIST_END && steps < list.pool.z; ++steps) {
    uvec4 node = pool.nodes[index];
    uvec4 e = uvec4(node.yzw, index);
    index = node.x;
    // Entries at or before `last` were composited in an earlier walk: they
    // become the empty marker and fall through every slot.
    e = entry_less(last, e) ? e : k_empty;
    INSERT_INTO_SLOTS
    // Whatever falls out of the last slot waits for the next walk.
    overflow += e != k_empty ? 1u : 0u;
  }
  COMPOSITE_SLOTS
  return overflow != 0u;
}

const uint k_max_walks = 8u;
#define WALK(n) if (more && walks > uint(n)) more = walk_list(head, pool, last, color, transmittance);

void main() {
  uvec2 pixel;
  if (!list_pixel(pixel)) return;
  uint head = list_head(pixel);
  if (head == LIST_END) return;
  NodePool pool = NodePool(list.pool.xy);

  vec3 color = vec3(0.0);
  float transmittance = 1.0;
  // The farthest entry composited so far; all zeros is below every fragment (distances are > 0).
  uvec4 last = uvec4(0);
  // Walks are a chain of calls, not a loop, so each is straight-line code around one list loop.
  uint walks = min(list.params.w, k_max_walks);
  bool more = walk_list(head, pool, last, color, transmittance);
  WALK(1) WALK(2) WALK(3) WALK(4) WALK(5) WALK(6) WALK(7)

  if (more) {  // every walk overflowed: the rest merge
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
  composite_over_opaque(pixel, color, transmittance);
}
