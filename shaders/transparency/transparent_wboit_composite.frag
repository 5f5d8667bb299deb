#version 460
// WBOIT composite: the weighted average colour sum(w alpha c) / sum(w alpha)
// covers 1 - revealage of the opaque image (out = (C, T): dst = C + T * dst).
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"

layout(set = 0, binding = WBOIT_COMPOSITE_BINDING_ACCUMULATION) uniform sampler2D accumulation;
layout(set = 0, binding = WBOIT_COMPOSITE_BINDING_REVEALAGE) uniform sampler2D revealage;
layout(location = 0) out vec4 out_radiance;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  float reveal = texelFetch(revealage, pixel, 0).r;
  if (reveal >= 1.0) discard;  // no transparent fragment here
  vec4 sum = texelFetch(accumulation, pixel, 0);
  vec3 average = sum.rgb / max(sum.a, 1e-30);
  out_radiance = vec4(average * (1.0 - reveal), reveal);
}
