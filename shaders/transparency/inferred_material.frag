#version 460
// Inferred lighting, material pass (output resolution): the BLEND draws again,
// sorted back to front by object and blended "over" the lit opaque image. Each
// fragment evaluates its material at full resolution (coverage, base colour,
// normal group), radiance = intercept + base colour * slope (inferred_lighting.frag),
// and reconstructs that lighting from the texels of its own stipple slot by
// discontinuity-sensitive filtering: the 2x2 nearest slot texels, bilinear
// weights times an id match (object and normal group) times a depth
// similarity. Without a match there (an edge, or a normal-group border) the
// 4x4 slot texels around it are searched for the object alone ("borrowed").
// A fragment whose surface holds no texel of its slot in that window (another
// surface of the same slot was nearer: a 4th layer, or two layers of one slot)
// is dropped and counted as lost; nothing is read outside the buffers.
#extension GL_GOOGLE_include_directive : require
#include "transparency/transparent_surface.glsl"
#include "transparency/inferred_dsf.glsl"

layout(early_fragment_tests) in;  // the counters must see only visible fragments

layout(set = 0, binding = INFERRED_MATERIAL_BINDING_INTERCEPT) uniform sampler2D light_intercept;  // fogged radiance at albedo 0
layout(set = 0, binding = INFERRED_MATERIAL_BINDING_SLOPE) uniform sampler2D light_slope;  // its change per unit albedo
layout(set = 0, binding = INFERRED_MATERIAL_BINDING_DSF) uniform usampler2D dsf_buffer;  // floatBitsToUint(distance), id
layout(set = 0, binding = INFERRED_MATERIAL_BINDING_COUNTERS) buffer Counters {
  uint counters[INFERRED_COUNTER_COUNT * INFERRED_COUNTER_LANES];
};

void count(uint counter) {
  uvec2 p = uvec2(gl_FragCoord.xy);
  atomicAdd(counters[counter * INFERRED_COUNTER_LANES + ((p.x + 7u * p.y) % INFERRED_COUNTER_LANES)], 1u);
}

layout(location = 0) out vec4 out_radiance;

// Large for texels at the fragment's own distance, small across a depth step.
float depth_weight(uint texel_distance_bits, float distance_m) {
  float relative = abs(uintBitsToFloat(texel_distance_bits) - distance_m) / max(distance_m, 1e-6);
  return 1.0 / (1e-3 + relative);
}

bool inside(ivec2 t, ivec2 size) { return all(greaterThanEqual(t, ivec2(0))) && all(lessThan(t, size)); }

void main() {
  TransparentCoverage c = transparent_coverage();
  if (!c.visible) discard;
  count(INFERRED_COUNTER_FRAGMENTS);
  SurfacePoint s = evaluate_material(c.m, c.i, c.base);
  uint object = inferred_object(draw.material.y);
  uint id = inferred_id(draw.material.y, s.n);

  ivec2 size = textureSize(dsf_buffer, 0);
  ivec2 offset = INFERRED_SLOT_OFFSET(draw.material.z);
  // The fragment in lighting-resolution texels, then on its slot's grid (slot texel k is at 2k + offset).
  vec2 position = gl_FragCoord.xy * vec2(size) * camera.viewport.zw;
  vec2 k = (position - vec2(offset) - 0.5) * 0.5;
  ivec2 k0 = ivec2(floor(k));
  vec2 f = k - vec2(k0);

  vec3 intercept = vec3(0.0), slope = vec3(0.0);
  float weight = 0.0;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      ivec2 t = 2 * (k0 + ivec2(i, j)) + offset;
      if (!inside(t, size)) continue;
      uvec2 dsf = texelFetch(dsf_buffer, t, 0).xy;
      if (dsf.y != id) continue;
      // + 1e-3: a matching texel on the far side of a grid line still counts.
      float bilinear = (i == 1 ? f.x : 1.0 - f.x) * (j == 1 ? f.y : 1.0 - f.y) + 1e-3;
      float w = bilinear * depth_weight(dsf.x, c.distance_m);
      intercept += w * texelFetch(light_intercept, t, 0).rgb;
      slope += w * texelFetch(light_slope, t, 0).rgb;
      weight += w;
    }
  if (weight == 0.0) {
    for (int j = -1; j <= 2; ++j)
      for (int i = -1; i <= 2; ++i) {
        ivec2 t = 2 * (k0 + ivec2(i, j)) + offset;
        if (!inside(t, size)) continue;
        uvec2 dsf = texelFetch(dsf_buffer, t, 0).xy;
        if ((dsf.y >> INFERRED_GROUP_BITS) != object) continue;
        vec2 d = vec2(k0 + ivec2(i, j)) - k;
        float w = depth_weight(dsf.x, c.distance_m) / (1.0 + dot(d, d));
        intercept += w * texelFetch(light_intercept, t, 0).rgb;
        slope += w * texelFetch(light_slope, t, 0).rgb;
        weight += w;
      }
    if (weight == 0.0) {
      count(INFERRED_COUNTER_LOST);
      discard;
    }
    count(INFERRED_COUNTER_BORROWED);
  }
  vec3 radiance = (intercept + s.base.rgb * slope) / weight;
  out_radiance = vec4(radiance * c.alpha, c.alpha);
}
