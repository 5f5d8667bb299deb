#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
// Inferred lighting: the opaque depth at lighting resolution, the farthest of
// the output pixels a texel covers, so a transparent surface visible in any of
// them reaches the G-buffer (the material pass tests the exact full-resolution
// depth again).
layout(set = 0, binding = INFERRED_DEPTH_BINDING_OPAQUE_DEPTH) uniform sampler2D opaque_depth;
layout(push_constant) uniform Push { uvec4 target_size; };  // xy: this pass's target size

void main() {
  ivec2 full = textureSize(opaque_depth, 0);
  // The G-buffer's viewport maps the output onto the whole target, so texel p
  // covers the output pixels [p, p + 1) * full / target.
  vec2 ratio = vec2(full) / vec2(target_size.xy);
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 first = ivec2(floor(vec2(p) * ratio));
  ivec2 last = min(ivec2(ceil(vec2(p + 1) * ratio)) - 1, full - 1);
  float farthest = 0.0;
  for (int y = first.y; y <= last.y; ++y)
    for (int x = first.x; x <= last.x; ++x) farthest = max(farthest, texelFetch(opaque_depth, ivec2(x, y), 0).r);
  gl_FragDepth = farthest;
}
