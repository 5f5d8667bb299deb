#version 460
// Output pass: exposure (from the exposure pass), ACES fitted tonemap, sRGB
// encoding into an RGBA8 image whose bytes are exactly what the PNG stores.
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
#include "shared/gpu_types.h"
#include "common/color.glsl"

layout(set = 0, binding = TONEMAP_BINDING_HDR) uniform sampler2D hdr_image;
layout(std430, set = 0, binding = TONEMAP_BINDING_EXPOSURE) readonly buffer Exposure { vec4 exposure; };  // x: multiplier
layout(push_constant) uniform Push { TonemapConstants tonemap; };

layout(location = 0) in vec2 in_uv;
layout(location = 0) out vec4 out_color;

void main() {
  vec3 hdr = texelFetch(hdr_image, ivec2(gl_FragCoord.xy), 0).rgb * tonemap.channel_scale.rgb;
  vec3 mapped = tonemap_aces_fitted(hdr * exposure.x);
  out_color = vec4(linear_to_srgb(mapped), 1.0);
}
