// Uniforms of the sun's cascaded shadow map, shared by C++ and GLSL (same
// conventions as gpu_types.h: vec4 and mat4 members only). The shadow node
// (passes/shadow_map_node.cpp) draws the casters with them and every node that
// lights a surface looks them up (common/sun_shadow.glsl).
#ifndef SKYGLASS_SHADOW_TYPES_H
#define SKYGLASS_SHADOW_TYPES_H

#define SHADOW_MAX_CASCADES 4
#define SHADOW_FILTER_HARD 0
#define SHADOW_FILTER_PCF 1
#define SHADOW_FILTER_PCSS 2

struct ShadowUniforms {
  // World -> the cascade's light clip space: x, y in -1..1 across the cascade's
  // square, z in 0..1 from the nearest to the farthest caster along the sun ray.
  mat4 cascade_view_projection[SHADOW_MAX_CASCADES];
  // x: world metres per shadow-map texel, y: metres of the depth range (z 0..1),
  // z: the cascade's far end, metres along the camera's forward axis; w: unused.
  vec4 cascade[SHADOW_MAX_CASCADES];
  vec4 camera_position;  // xyz: world metres
  vec4 camera_forward;   // xyz: unit view direction (world)
  vec4 to_sun;           // xyz: unit vector towards the sun (world)
  // x: cascades drawn (0: no shadow, every lookup is 1), y: SHADOW_FILTER_*,
  // z: tan of the sun's angular radius, w: 1 / cascades (the atlas holds one column per cascade)
  vec4 params;
  // x: normal offset, texels; y: depth bias, texels; z: PCF kernel radius, texels;
  // w: largest PCSS kernel radius, texels
  vec4 bias;
};

#endif
