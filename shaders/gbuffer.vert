#version 460
// G-buffer vertex stage: object -> world -> clip, normals by the inverse transpose.
#extension GL_GOOGLE_include_directive : require
#include "shared/gpu_types.h"

layout(set = 0, binding = 0) uniform Camera { CameraUniforms camera; };
layout(push_constant) uniform Push { DrawConstants draw; };

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;

layout(location = 0) out vec3 out_normal;
layout(location = 1) out vec2 out_uv;

void main() {
  vec4 world = draw.world * vec4(in_position, 1.0);
  mat3 normal_matrix = transpose(mat3(draw.normal_row0.xyz, draw.normal_row1.xyz, draw.normal_row2.xyz));
  out_normal = normal_matrix * in_normal;
  out_uv = in_uv;
  gl_Position = camera.view_projection * world;
}
