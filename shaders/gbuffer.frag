#version 460
// G-buffer fragment stage: resolves a glTF material (textures per slot with
// KHR_texture_transform and TEXCOORD_0/1, normal map, occlusion, emissive,
// MASK cutoff, unlit) into the G-buffer targets.
#extension GL_GOOGLE_include_directive : require
#include "shared/gpu_types.h"

layout(set = 0, binding = 1) readonly buffer Materials { MaterialData materials[]; };
// One binding per MATERIAL_SLOT_* (2 + slot). sRGB slots (base colour,
// emissive) are sRGB image views, so every sample here is linear.
layout(set = 0, binding = 2) uniform sampler2D base_color_texture;
layout(set = 0, binding = 3) uniform sampler2D metallic_roughness_texture;
layout(set = 0, binding = 4) uniform sampler2D normal_texture;
layout(set = 0, binding = 5) uniform sampler2D occlusion_texture;
layout(set = 0, binding = 6) uniform sampler2D emissive_texture;
layout(push_constant) uniform Push { DrawConstants draw; };

layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec2 in_uv;
layout(location = 2) in vec2 in_uv1;
layout(location = 3) in vec3 in_tangent;
layout(location = 4) in vec3 in_bitangent;

layout(location = 0) out vec4 out_albedo;    // RGBA8_SRGB: linear base colour, a = 1
layout(location = 1) out vec4 out_normal;    // RGBA16F: world normal, a = 1 marks geometry
layout(location = 2) out vec4 out_material;  // RGBA8: metallic, roughness, occlusion, unlit
layout(location = 3) out vec4 out_emissive;  // RGBA16F: emitted radiance (linear), a = 0

bool has_texture(MaterialData m, int slot) { return (m.flags.x & (1u << slot)) != 0u; }

// The slot's UV set, through its KHR_texture_transform.
vec2 slot_uv(MaterialData m, int slot) {
  vec3 uv = vec3((m.flags.z & (1u << slot)) != 0u ? in_uv1 : in_uv, 1.0);
  return vec2(dot(m.uv_transform[2 * slot].xyz, uv), dot(m.uv_transform[2 * slot + 1].xyz, uv));
}

void main() {
  MaterialData m = materials[draw.material.x];
  vec4 base = m.base_color_factor;
  if (has_texture(m, MATERIAL_SLOT_BASE_COLOR))
    base *= texture(base_color_texture, slot_uv(m, MATERIAL_SLOT_BASE_COLOR));
  if (m.params.w == 1.0 && base.a < m.params.z) discard;  // alphaMode MASK

  vec3 n = normalize(in_normal);
  vec3 t = in_tangent;
  vec3 b = in_bitangent;
  // Double-sided surfaces are lit from the side the camera sees (glTF spec
  // 3.9.5): the whole tangent frame flips, as in the Khronos sample viewer.
  if (!gl_FrontFacing && m.flags.y != 0u) {
    n = -n;
    t = -t;
    b = -b;
  }
  if (has_texture(m, MATERIAL_SLOT_NORMAL) && dot(t, t) > 1e-12 && dot(b, b) > 1e-12) {
    vec3 tn = texture(normal_texture, slot_uv(m, MATERIAL_SLOT_NORMAL)).xyz * 2.0 - 1.0;
    tn.xy *= m.params2.x;  // normalTexture.scale
    vec3 mapped = mat3(normalize(t), normalize(b), n) * tn;
    if (dot(mapped, mapped) > 1e-12) n = normalize(mapped);
  }

  float metallic = m.params.x, roughness = m.params.y;
  if (has_texture(m, MATERIAL_SLOT_METALLIC_ROUGHNESS)) {
    vec4 mr = texture(metallic_roughness_texture, slot_uv(m, MATERIAL_SLOT_METALLIC_ROUGHNESS));
    roughness *= mr.g;
    metallic *= mr.b;
  }
  float occlusion = 1.0;
  if (has_texture(m, MATERIAL_SLOT_OCCLUSION))
    occlusion = 1.0 + m.params2.y * (texture(occlusion_texture, slot_uv(m, MATERIAL_SLOT_OCCLUSION)).r - 1.0);
  vec3 emissive = m.emissive_factor.rgb;
  if (has_texture(m, MATERIAL_SLOT_EMISSIVE))
    emissive *= texture(emissive_texture, slot_uv(m, MATERIAL_SLOT_EMISSIVE)).rgb;

  bool unlit = m.flags.w != 0u;
  // KHR_materials_unlit: the base colour is the radiance; lighting skips it.
  if (unlit) emissive = base.rgb;

  out_albedo = vec4(base.rgb, 1.0);
  out_normal = vec4(n, 1.0);
  out_material = vec4(clamp(metallic, 0.0, 1.0), clamp(roughness, 0.0, 1.0), clamp(occlusion, 0.0, 1.0),
                      unlit ? 1.0 : 0.0);
  out_emissive = vec4(emissive, 0.0);
}
