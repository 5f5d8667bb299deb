#version 460
// Sky visibility: does any pixel of this frame show the background (the sky,
// or the planet's ground beyond the scene)? Reads every texel of the G-buffer
// depth (no subsampling: a single background pixel must be found) and sets the
// predicate to 1 if one is at the far plane, with the same test the lighting
// pass uses to shade a pixel as background (depth >= 1). The predicate holds 0
// on entry (the host clears it) and drives VK_EXT_conditional_rendering around
// the sky-only work (passes/atmosphere/sky_visibility_node.hpp).
#extension GL_GOOGLE_include_directive : require
layout(local_size_x = 16, local_size_y = 16) in;

layout(set = 0, binding = 0) uniform sampler2D gbuffer_depth;
layout(std430, set = 0, binding = 1) buffer Predicate { uint sky_visible; };

shared uint group_sees_background;

void main() {
  if (gl_LocalInvocationIndex == 0u) group_sees_background = 0u;
  barrier();
  ivec2 size = textureSize(gbuffer_depth, 0);
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (all(lessThan(pixel, size)) && texelFetch(gbuffer_depth, pixel, 0).r >= 1.0)
    atomicOr(group_sees_background, 1u);
  barrier();
  // One global atomic per workgroup that found a background pixel.
  if (gl_LocalInvocationIndex == 0u && group_sees_background != 0u) atomicOr(sky_visible, 1u);
}
