#version 460
// WBOIT accumulation (McGuire & Bavoil 2013): attachment 0 sums w * (alpha c, alpha)
// (blend ONE, ONE), attachment 1 multiplies the revealage by (1 - alpha)
// (blend ZERO, ONE_MINUS_SRC_COLOR on a buffer cleared to 1).
#extension GL_GOOGLE_include_directive : require
#include "transparency/transparent_surface.glsl"
#include "transparency/wboit_weight.glsl"

layout(early_fragment_tests) in;
layout(location = 0) out vec4 out_accumulation;
layout(location = 1) out vec4 out_revealage;

void main() {
  TransparentFragment f = shade_transparent_fragment();
  if (!f.visible) discard;
  out_accumulation = f.premultiplied * wboit_weight(f.distance_m, f.premultiplied.a);
  out_revealage = vec4(f.premultiplied.a);
}
