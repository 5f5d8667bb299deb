// glTF metallic-roughness material evaluation, shared by the G-buffer and the
// transparency passes so a surface looks the same whichever node draws it.
// Before including, declare the material's samplers (one per MATERIAL_SLOT_*):
//   base_color_texture, metallic_roughness_texture, normal_texture,
//   occlusion_texture, emissive_texture
// sRGB slots (base colour, emissive) are sRGB image views, so every sample is linear.
// A shader may also define MATERIAL_COMPILED_SLOTS (a bit per slot, e.g. a
// specialization constant) to leave out the slots its pipeline never samples.
#ifndef SKYGLASS_MATERIAL_GLSL
#define SKYGLASS_MATERIAL_GLSL

#ifndef MATERIAL_COMPILED_SLOTS
#define MATERIAL_COMPILED_SLOTS 0x1Fu
#endif

// The interpolated vertex attributes a material reads. Texture coordinates and
// the texture mask come from the vertex stage (gbuffer.vert), never from the
// material buffer: mip selection must see valid values in helper lanes
// (common/material_uv.glsl).
struct MaterialInputs {
  vec3 normal;
  vec4 slot_uv[3];  // material_slot_uvs(): the slot's UV set through its KHR_texture_transform
  vec3 tangent;
  vec3 bitangent;
  vec4 color;  // COLOR_0
  bool front_facing;
  uint textured;  // bit per slot with a texture (MaterialData::flags.x, flat)
};

// A resolved surface point.
struct SurfacePoint {
  vec4 base;        // linear base colour x COLOR_0; a = coverage
  vec3 n;           // unit shading normal, facing the viewer for double-sided materials
  float metallic;
  float roughness;
  float occlusion;  // 1 = none
  vec3 emissive;    // emitted radiance; for unlit materials the base colour
  bool unlit;       // KHR_materials_unlit
};

// The branch on this is uniform across every quad (a flat input), so implicit
// derivatives inside it are defined.
bool material_has_texture(MaterialInputs i, int slot) {
  return (MATERIAL_COMPILED_SLOTS & (1u << slot)) != 0u && (i.textured & (1u << slot)) != 0u;
}

vec2 material_slot_uv(int slot, MaterialInputs i) {
  vec4 pair = i.slot_uv[slot / 2];
  return (slot & 1) == 0 ? pair.xy : pair.zw;
}

// Base colour and coverage only (what alpha tests need before the rest).
vec4 material_base_color(MaterialData m, MaterialInputs i) {
  vec4 base = m.base_color_factor * i.color;
  if (material_has_texture(i, MATERIAL_SLOT_BASE_COLOR))
    base *= texture(base_color_texture, material_slot_uv(MATERIAL_SLOT_BASE_COLOR, i));
  return base;
}

SurfacePoint evaluate_material(MaterialData m, MaterialInputs i, vec4 base) {
  SurfacePoint s;
  s.base = base;
  vec3 n = normalize(i.normal);
  vec3 t = i.tangent;
  vec3 b = i.bitangent;
  // Double-sided surfaces are lit from the side the camera sees (glTF spec
  // 3.9.5): the whole tangent frame flips, as in the Khronos sample viewer.
  if (!i.front_facing && m.flags.y != 0u) {
    n = -n;
    t = -t;
    b = -b;
  }
  if (material_has_texture(i, MATERIAL_SLOT_NORMAL) && dot(t, t) > 1e-12 && dot(b, b) > 1e-12) {
    vec3 tn = texture(normal_texture, material_slot_uv(MATERIAL_SLOT_NORMAL, i)).xyz * 2.0 - 1.0;
    tn.xy *= m.params2.x;  // normalTexture.scale
    vec3 mapped = mat3(normalize(t), normalize(b), n) * tn;
    if (dot(mapped, mapped) > 1e-12) n = normalize(mapped);
  }
  s.n = n;

  s.metallic = m.params.x;
  s.roughness = m.params.y;
  if (material_has_texture(i, MATERIAL_SLOT_METALLIC_ROUGHNESS)) {
    vec4 mr = texture(metallic_roughness_texture, material_slot_uv(MATERIAL_SLOT_METALLIC_ROUGHNESS, i));
    s.roughness *= mr.g;
    s.metallic *= mr.b;
  }
  s.metallic = clamp(s.metallic, 0.0, 1.0);
  s.roughness = clamp(s.roughness, 0.0, 1.0);
  s.occlusion = 1.0;
  if (material_has_texture(i, MATERIAL_SLOT_OCCLUSION))
    s.occlusion = 1.0 + m.params2.y * (texture(occlusion_texture, material_slot_uv(MATERIAL_SLOT_OCCLUSION, i)).r - 1.0);
  s.occlusion = clamp(s.occlusion, 0.0, 1.0);
  s.emissive = m.emissive_factor.rgb;
  if (material_has_texture(i, MATERIAL_SLOT_EMISSIVE))
    s.emissive *= texture(emissive_texture, material_slot_uv(MATERIAL_SLOT_EMISSIVE, i)).rgb;
  s.unlit = m.flags.w != 0u;
  // KHR_materials_unlit: the base colour (x COLOR_0) is the radiance; lighting skips it.
  if (s.unlit) s.emissive = base.rgb;
  return s;
}

#endif
