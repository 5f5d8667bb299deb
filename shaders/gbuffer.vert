#version 460
// Scene vertex stage, shared by the G-buffer and every transparency pass:
// object -> world -> clip. Normals go through the inverse transpose; the
// tangent frame is built in object space and then transformed, so mirrored
// (negative-determinant) transforms stay correct. Each material slot's texture
// coordinate (UV set and KHR_texture_transform) and the material's texture mask
// are computed here, so the fragment stage's mip selection depends on
// varyings only (common/material_uv.glsl says why).
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
#include "shared/gpu_types.h"
#include "common/material_uv.glsl"

layout(set = 0, binding = SCENE_BINDING_CAMERA) uniform Camera { CameraUniforms camera; };
layout(set = 0, binding = SCENE_BINDING_MATERIALS) readonly buffer Materials { MaterialData materials[]; };
layout(push_constant) uniform Push { DrawConstants draw; };

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) in vec2 in_uv1;
layout(location = 4) in vec4 in_tangent;  // xyz tangent, w bitangent sign
layout(location = 5) in vec4 in_color;    // COLOR_0, linear

layout(location = 0) out vec3 out_normal;
layout(location = 1) out vec3 out_tangent;
layout(location = 2) out vec3 out_bitangent;
layout(location = 3) out vec4 out_color;
layout(location = 4) out vec3 out_world;        // world metres (lighting of transparent fragments)
layout(location = 5) out vec4 out_slot_uv[3];   // locations 5-7: material_slot_uvs()
layout(location = 8) flat out uint out_textured; // MaterialData::flags.x
layout(location = 9) out vec3 out_from_camera;  // world - camera position: the exact view distance

void main() {
  vec4 world = draw.world * vec4(in_position, 1.0);
  mat3 normal_matrix = transpose(mat3(draw.normal_row0.xyz, draw.normal_row1.xyz, draw.normal_row2.xyz));
  out_normal = normal_matrix * in_normal;
  // Tangent and bitangent are surface directions: they transform like positions.
  mat3 m = mat3(draw.world);
  out_tangent = m * in_tangent.xyz;
  out_bitangent = m * (cross(in_normal, in_tangent.xyz) * in_tangent.w);
  out_color = in_color;
  out_world = world.xyz;
  out_from_camera = world.xyz - camera.position.xyz;
  MaterialData material = materials[draw.material.x];
  material_slot_uvs(material, in_uv, in_uv1, out_slot_uv);
  out_textured = material.flags.x;
  gl_Position = camera.view_projection * world;
}
