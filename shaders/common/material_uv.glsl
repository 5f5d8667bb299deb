// KHR_texture_transform and the per-slot UV set, applied in the vertex stage.
//
// Why the vertex stage: the fragment stage's texture() picks its mip level from
// the screen-space derivatives of the coordinate across a 2x2 quad, helper lanes
// included. Mesa's llvmpipe (lavapipe) 22.3 returns 0 for storage-buffer loads
// in helper lanes, so a transform read from the material SSBO in the fragment
// stage turned every helper lane's UV into (0, 0): quads on a triangle's edge
// then read a far too coarse level (docs/raster-fidelity.md). Interpolated
// varyings are valid in helper lanes on every driver, so the fragment stage
// derives texture coordinates from varyings alone. This is the one place that
// workaround lives; it is also correct (and as cheap) on conforming drivers.
#ifndef SKYGLASS_MATERIAL_UV_GLSL
#define SKYGLASS_MATERIAL_UV_GLSL

// The slot's UV set (TEXCOORD_0 or _1), through its KHR_texture_transform.
vec2 material_transformed_uv(MaterialData m, int slot, vec2 uv0, vec2 uv1) {
  vec3 uv = vec3((m.flags.z & (1u << slot)) != 0u ? uv1 : uv0, 1.0);
  return vec2(dot(m.uv_transform[2 * slot].xyz, uv), dot(m.uv_transform[2 * slot + 1].xyz, uv));
}

// Every slot's coordinate, two per vec4: slots 0|1, 2|3, 4 (zw unused).
void material_slot_uvs(MaterialData m, vec2 uv0, vec2 uv1, out vec4 uvs[3]) {
  uvs[0] = vec4(material_transformed_uv(m, 0, uv0, uv1), material_transformed_uv(m, 1, uv0, uv1));
  uvs[1] = vec4(material_transformed_uv(m, 2, uv0, uv1), material_transformed_uv(m, 3, uv0, uv1));
  uvs[2] = vec4(material_transformed_uv(m, 4, uv0, uv1), 0.0, 0.0);
}

#endif
