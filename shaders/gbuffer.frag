#version 460
// G-buffer fragment stage: resolves a glTF material (common/material.glsl:
// textures per slot with KHR_texture_transform and TEXCOORD_0/1, COLOR_0,
// normal map, occlusion, emissive, unlit) and the MASK cutoff into the
// G-buffer targets.
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
#include "shared/gpu_types.h"

layout(set = 0, binding = SCENE_BINDING_MATERIALS) readonly buffer Materials { MaterialData materials[]; };
layout(set = 0, binding = SCENE_BINDING_TEXTURES + MATERIAL_SLOT_BASE_COLOR) uniform sampler2D base_color_texture;
layout(set = 0, binding = SCENE_BINDING_TEXTURES + MATERIAL_SLOT_METALLIC_ROUGHNESS) uniform sampler2D metallic_roughness_texture;
layout(set = 0, binding = SCENE_BINDING_TEXTURES + MATERIAL_SLOT_NORMAL) uniform sampler2D normal_texture;
layout(set = 0, binding = SCENE_BINDING_TEXTURES + MATERIAL_SLOT_OCCLUSION) uniform sampler2D occlusion_texture;
layout(set = 0, binding = SCENE_BINDING_TEXTURES + MATERIAL_SLOT_EMISSIVE) uniform sampler2D emissive_texture;
layout(push_constant) uniform Push { DrawConstants draw; };

// The pipeline's variant (passes/gbuffer_variant.hpp). The defaults are the
// general shader: every slot may be sampled, MASK materials may discard.
layout(constant_id = 0) const uint k_compiled_slots = 0x1Fu;
layout(constant_id = 1) const bool k_alpha_test = true;
#define MATERIAL_COMPILED_SLOTS k_compiled_slots

#include "common/material.glsl"

layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_tangent;
layout(location = 2) in vec3 in_bitangent;
layout(location = 3) in vec4 in_color;
layout(location = 5) in vec4 in_slot_uv[3];
layout(location = 8) flat in uint in_textured;
layout(location = 9) in vec3 in_from_camera;

layout(location = 0) out vec4 out_albedo;    // RGBA8_SRGB: linear base colour, a = 1
layout(location = 1) out vec4 out_normal;    // RGBA16F: world normal, a = 1 marks geometry
layout(location = 2) out vec4 out_material;  // RGBA8: metallic, roughness, occlusion, unlit
// RGBA32F: emitted radiance (linear); a: distance from the camera in metres, from
// the interpolated camera-relative position. The lighting passes take the
// distance from here, not from the depth buffer, whose 24-bit-mantissa
// quantisation near 1 is centimetres at 100 m (docs/raster-fidelity.md).
layout(location = 3) out vec4 out_emissive;

void main() {
  MaterialData m = materials[draw.material.x];
  MaterialInputs i = MaterialInputs(in_normal, in_slot_uv, in_tangent, in_bitangent, in_color, gl_FrontFacing, in_textured);
  vec4 base = material_base_color(m, i);
  // alphaMode MASK. Compiled out of the OPAQUE variants, which keeps early depth testing on for them.
  if (k_alpha_test && m.params.w == 1.0 && base.a < m.params.z) discard;
  SurfacePoint s = evaluate_material(m, i, base);

  out_albedo = vec4(s.base.rgb, 1.0);
  out_normal = vec4(s.n, 1.0);
  out_material = vec4(s.metallic, s.roughness, s.occlusion, s.unlit ? 1.0 : 0.0);
  out_emissive = vec4(s.emissive, length(in_from_camera));
}
