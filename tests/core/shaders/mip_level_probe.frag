#version 460
// Driver probe (tests/core/helper_lane_lod_test.cpp): samples a texture whose
// mip levels are distinct solid values with implicit derivatives and writes
// the level it read. The UV is the interpolated varying times a scale of 1.0
// read from the source the specialization constant names, so the only
// difference between the variants is where a uniform value comes from: a
// driver that gives helper lanes wrong values from one source picks wrong
// levels on the quads that straddle a triangle's edge.
layout(constant_id = 0) const uint k_source = 0u;  // 0 none, 1 storage buffer, 2 push constant, 3 uniform buffer

layout(set = 0, binding = 0) uniform sampler2D levels;  // level L holds the value 16 L / 255 in red
layout(set = 0, binding = 1) readonly buffer StorageScale { vec4 storage_scale; };
layout(set = 0, binding = 2) uniform UniformScale { vec4 uniform_scale; };
layout(push_constant) uniform Push {
  vec4 clip[4];
  vec4 uv[2];
  vec4 scale;
} pc;

layout(location = 0) in vec2 in_uv;
layout(location = 0) out float out_level;

void main() {
  vec2 scale = vec2(1.0);
  if (k_source == 1u) scale = storage_scale.xy;
  if (k_source == 2u) scale = pc.scale.xy;
  if (k_source == 3u) scale = uniform_scale.xy;
  out_level = texture(levels, in_uv * scale).r * (255.0 / 16.0);
}
