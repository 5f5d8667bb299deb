#version 460
// The sun's shadow casters: scene geometry into one cascade of the shadow map
// (DrawConstants::material.z picks the cascade), with the base colour's texture
// coordinate and coverage for MASK cut-outs (shadow_caster.frag).
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
#include "shared/gpu_types.h"
#include "shared/shadow_types.h"
#include "common/material_uv.glsl"

layout(set = 0, binding = SHADOW_CASTER_BINDING_SHADOW) uniform Shadow { ShadowUniforms shadow; };
layout(set = 0, binding = SHADOW_CASTER_BINDING_MATERIALS) readonly buffer Materials { MaterialData materials[]; };
layout(push_constant) uniform Push { DrawConstants draw; };

layout(location = 0) in vec3 in_position;
layout(location = 2) in vec2 in_uv;
layout(location = 3) in vec2 in_uv1;
layout(location = 5) in vec4 in_color;  // COLOR_0, linear

layout(location = 0) out vec2 out_base_uv;         // the base colour slot's UV (material_slot_uvs)
layout(location = 1) out float out_alpha;          // base colour factor x COLOR_0 coverage
layout(location = 2) flat out uint out_textured;  // MaterialData::flags.x

void main() {
  MaterialData material = materials[draw.material.x];
  vec4 uvs[3];
  material_slot_uvs(material, in_uv, in_uv1, uvs);
  out_base_uv = uvs[MATERIAL_SLOT_BASE_COLOR / 2].xy;
  out_alpha = material.base_color_factor.a * in_color.a;
  out_textured = material.flags.x;
  gl_Position = shadow.cascade_view_projection[draw.material.z] * (draw.world * vec4(in_position, 1.0));
}
