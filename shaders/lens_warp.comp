#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
// Lens warp: resamples the wide pinhole render into the distorted camera image.
// Each output pixel has a precomputed source position (the host inverts the lens
// model once per lens and size); radiance is bilinear, distance nearest (blending
// distances across an edge would invent surfaces). Pixels outside the lens's
// field of view (source position negative) are black with infinite distance.
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = LENS_WARP_BINDING_SOURCE_RADIANCE, rgba32f) uniform readonly image2D source_radiance;
layout(set = 0, binding = LENS_WARP_BINDING_SOURCE_DISTANCE, r32f) uniform readonly image2D source_distance;
layout(std430, set = 0, binding = LENS_WARP_BINDING_MAP) readonly buffer Map { vec2 source_position[]; };
layout(set = 0, binding = LENS_WARP_BINDING_RADIANCE, rgba32f) uniform writeonly image2D out_radiance;
layout(set = 0, binding = LENS_WARP_BINDING_DISTANCE, r32f) uniform writeonly image2D out_distance;
layout(push_constant) uniform Push { uvec4 sizes; };  // output w, h; source w, h

void main() {
  uvec2 id = gl_GlobalInvocationID.xy;
  if (id.x >= sizes.x || id.y >= sizes.y) return;
  vec2 p = source_position[id.y * sizes.x + id.x];
  if (p.x < 0.0 || p.y < 0.0) {
    imageStore(out_radiance, ivec2(id), vec4(0.0, 0.0, 0.0, 1.0));
    imageStore(out_distance, ivec2(id), vec4(uintBitsToFloat(0x7f800000u)));
    return;
  }
  ivec2 last = ivec2(sizes.zw) - 1;
  vec2 base = floor(p);
  vec2 f = p - base;
  ivec2 i0 = clamp(ivec2(base), ivec2(0), last);
  ivec2 i1 = clamp(ivec2(base) + 1, ivec2(0), last);
  vec4 c00 = imageLoad(source_radiance, ivec2(i0.x, i0.y));
  vec4 c10 = imageLoad(source_radiance, ivec2(i1.x, i0.y));
  vec4 c01 = imageLoad(source_radiance, ivec2(i0.x, i1.y));
  vec4 c11 = imageLoad(source_radiance, ivec2(i1.x, i1.y));
  vec4 radiance = mix(mix(c00, c10, f.x), mix(c01, c11, f.x), f.y);
  ivec2 nearest = clamp(ivec2(floor(p + 0.5)), ivec2(0), last);
  imageStore(out_radiance, ivec2(id), radiance);
  imageStore(out_distance, ivec2(id), imageLoad(source_distance, nearest));
}
