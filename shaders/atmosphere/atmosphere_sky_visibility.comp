#version 460
// Sky visibility: does any pixel of this frame show the background (the sky,
// or the planet's ground beyond the scene)? Reads every texel of the G-buffer
// depth (no subsampling: a single background pixel must be found) and sets the
// predicate to 1 if one is at the far plane, with the same test the lighting
// pass uses to shade a pixel as background (depth >= 1). The predicate holds 0
// on entry (the host clears it) and drives VK_EXT_conditional_rendering around
// the sky-only work (passes/atmosphere/sky_visibility_node.hpp).
//
// Each invocation walks a TILE x TILE block, and only an invocation that found
// a background texel touches the predicate. No shared memory and no barrier():
// llvmpipe runs a workgroup with barriers as coroutines: 16 x 16 groups with one
// texel per invocation, a shared flag and two barriers took 56 ms at 1080p where
// this takes 10-12 ms (loaded 2-core machine). textureGather (4 texels a fetch)
// measured ~1.5x faster still, but its texel selection at quad corners rests on
// rounding; a plain texelFetch of each texel is conservative by construction.
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
layout(local_size_x = 8, local_size_y = 8) in;
const int TILE = 8;  // texels per invocation along x and y (k_tile in sky_visibility_node.cpp)

layout(set = 0, binding = SKY_VISIBILITY_BINDING_DEPTH) uniform sampler2D gbuffer_depth;
layout(std430, set = 0, binding = SKY_VISIBILITY_BINDING_PREDICATE) buffer Predicate { uint sky_visible; };

void main() {
  ivec2 size = textureSize(gbuffer_depth, 0);
  ivec2 origin = ivec2(gl_GlobalInvocationID.xy) * TILE;
  bool background = false;
  for (int y = 0; y < TILE; ++y)
    for (int x = 0; x < TILE; ++x) {
      // Past the edge the last texel is read again: every texel is still read at least once.
      ivec2 pixel = min(origin + ivec2(x, y), size - 1);
      background = background || texelFetch(gbuffer_depth, pixel, 0).r >= 1.0;
    }
  if (background) atomicOr(sky_visible, 1u);
}
