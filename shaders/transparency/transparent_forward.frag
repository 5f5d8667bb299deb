#version 460
// Forward transparency: each fragment is blended "over" what is already there
// (premultiplied; blend ONE, ONE_MINUS_SRC_ALPHA). The draws arrive sorted back
// to front by object, so the result is exact only where objects do not overlap
// in depth.
#extension GL_GOOGLE_include_directive : require
#include "transparency/transparent_surface.glsl"

layout(early_fragment_tests) in;
layout(location = 0) out vec4 out_radiance;

void main() {
  TransparentFragment f = shade_transparent_fragment();
  if (!f.visible) discard;
  out_radiance = f.premultiplied;
}
