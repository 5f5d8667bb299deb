// The sun's shadow at a surface point: the fraction of the sun's disc seen from
// it (1 lit, 0 in shadow), looked up in the cascaded shadow map of
// passes/shadow_map_node.cpp. It multiplies the sun's direct light only; sky
// irradiance is unaffected. Needs the lighting environment's shadow bindings
// (common/lighting_environment.glsl with LIGHTING_READS_SHADOW).
//   hard  one comparison at the nearest texel
//   pcf   16 bilinear comparisons on a fixed disc of bias.z texels
//   pcss  blocker search, then a disc sized by the receiver-occluder distance
//         times tan(sun angular radius): the penumbra of a disc-shaped sun
// Every comparison is made against the receiver's own plane extrapolated to the
// sample (the normal gives its depth slope in light space), so a lit plane does
// not shadow itself however grazing the sun and however wide the kernel (no acne).
// Points beyond the last cascade, outside every cascade's square, or facing away
// from the sun (no direct light to darken) are lit.
#ifndef SKYGLASS_SUN_SHADOW_GLSL
#define SKYGLASS_SUN_SHADOW_GLSL

#include "shared/shadow_types.h"

// 16 points of a Poisson disc in the unit circle (fixed: frames are deterministic
// and free of per-pixel noise).
const vec2 k_shadow_disc[16] = vec2[](
    vec2(-0.9420, -0.3991), vec2(0.9456, -0.7689), vec2(-0.0942, -0.9294), vec2(0.3450, 0.2939),
    vec2(-0.9159, 0.4577), vec2(-0.8154, -0.8791), vec2(-0.3828, 0.2768), vec2(0.9748, 0.7565),
    vec2(0.4432, -0.9751), vec2(0.5374, -0.4737), vec2(-0.2650, -0.4189), vec2(0.7920, 0.1909),
    vec2(-0.2419, 0.9971), vec2(-0.8141, 0.9144), vec2(0.1998, 0.7864), vec2(0.1438, -0.1410));

// One cascade lookup: atlas position, the receiver's depth and its slope, in
// depth units per texel along the atlas axes.
struct ShadowLookup {
  vec2 uv;         // atlas coordinates
  float z;         // receiver depth at uv (0..1 of the cascade's range)
  vec2 slope;      // dz per texel along u and v
  vec2 texel_uv;   // one texel in atlas coordinates
  vec4 square;     // the cascade's square in the atlas, half a texel in
};

// Filtered comparisons over a disc of `radius` texels; `bias` in depth units.
float shadow_disc(ShadowLookup l, float radius, float bias) {
  float lit = 0.0;
  for (int k = 0; k < 16; ++k) {
    vec2 offset = k_shadow_disc[k] * radius;
    vec2 uv = clamp(l.uv + offset * l.texel_uv, l.square.xy, l.square.zw);
    lit += texture(shadow_map, vec3(uv, l.z + dot(l.slope, offset) - bias));
  }
  return lit / 16.0;
}

float sun_shadow(vec3 world, vec3 n) {
  int count = int(shadow.params.x);
  if (count == 0) return 1.0;
  float ndl = dot(n, shadow.to_sun.xyz);
  if (ndl <= 0.0) return 1.0;
  float along = dot(world - shadow.camera_position.xyz, shadow.camera_forward.xyz);
  int c = 0;
  while (c < count - 1 && along > shadow.cascade[c].z) ++c;
  if (along > shadow.cascade[count - 1].z) return 1.0;
  mat4 m = shadow.cascade_view_projection[c];
  float texel = shadow.cascade[c].x, range = shadow.cascade[c].y;
  // The lookup leaves the surface along its normal by bias.x texels: a margin
  // against the depth quantisation of curved and bumpy receivers.
  vec4 clip = m * vec4(world + n * (shadow.bias.x * texel), 1.0);
  vec2 local = clip.xy * 0.5 + 0.5;
  if (any(lessThan(local, vec2(0.0))) || any(greaterThan(local, vec2(1.0))) || clip.z > 1.0) return 1.0;

  ShadowLookup l;
  ivec2 size = textureSize(shadow_map, 0);
  l.texel_uv = 1.0 / vec2(size);
  float column = shadow.params.w;
  l.uv = vec2((float(c) + local.x) * column, local.y);
  l.square = vec4(float(c) * column + 0.5 * l.texel_uv.x, 0.5 * l.texel_uv.y,
                  float(c + 1) * column - 0.5 * l.texel_uv.x, 1.0 - 0.5 * l.texel_uv.y);
  // The receiver plane in light space: the rows of m are right / r, up / r and
  // along / range, so its depth changes by -(n.right / n.along) texels of
  // distance per texel along u (likewise v), n.along = -n.l clamped off 0.
  vec3 to_right = vec3(m[0][0], m[1][0], m[2][0]), to_up = vec3(m[0][1], m[1][1], m[2][1]);
  float n_along = -max(ndl, 0.05);
  vec2 n_plane = vec2(dot(n, normalize(to_right)), dot(n, normalize(to_up)));
  l.slope = -n_plane / n_along * texel / range;
  l.z = clip.z;
  // The bilinear footprint and the stored texels' own quantisation: one texel of slope.
  float tan_theta = min(sqrt(max(1.0 - ndl * ndl, 0.0)) / max(ndl, 0.05), 20.0);
  float bias = (shadow.bias.y * texel + texel * tan_theta) / range;

  int filter_mode = int(shadow.params.y);
  if (filter_mode == SHADOW_FILTER_HARD) {
    // The nearest texel's centre, the receiver plane extrapolated there.
    vec2 texels = l.uv * vec2(size);
    vec2 centre = floor(texels) + 0.5;
    return texture(shadow_map, vec3(centre * l.texel_uv, l.z + dot(l.slope, centre - texels) - shadow.bias.y * texel / range));
  }
  if (filter_mode == SHADOW_FILTER_PCF) return shadow_disc(l, shadow.bias.z, bias);
  // PCSS: the average depth of the blockers within the widest penumbra, then
  // the penumbra of a sun of angular radius atan(params.z) behind them.
  float search = shadow.bias.w;
  float blockers = 0.0, blocker_depth = 0.0;
  for (int k = 0; k < 16; ++k) {
    vec2 offset = k_shadow_disc[k] * search;
    float receiver = l.z + dot(l.slope, offset) - bias;
    float d = texture(shadow_depth, clamp(l.uv + offset * l.texel_uv, l.square.xy, l.square.zw)).r;
    if (d < receiver) {
      blockers += 1.0;
      blocker_depth += d;
    }
  }
  if (blockers == 0.0) return 1.0;
  float distance_m = max(l.z - blocker_depth / blockers, 0.0) * range;
  float radius = clamp(distance_m * shadow.params.z / texel, 1.0, shadow.bias.w);
  return shadow_disc(l, radius, bias);
}

#endif
