#version 460
// Inferred lighting, G-buffer pass (lighting resolution): each transparent
// draw writes its material into the texels of its stipple slot only (one texel
// of every 2x2 quad, DrawConstants.material.z = slot), with depth test and
// write against the downsampled opaque depth, so per slot the nearest surface
// keeps the texel. The DSF target holds what the material pass matches texels
// by: the distance and (draw + 1, normal group).
#extension GL_GOOGLE_include_directive : require
#include "transparency/transparent_surface.glsl"
#include "transparency/inferred_dsf.glsl"

layout(location = 0) out vec4 out_albedo;    // RGBA16F: linear base colour
layout(location = 1) out vec4 out_normal;    // RGBA16F: world normal
layout(location = 2) out vec4 out_material;  // RGBA8: metallic, roughness, occlusion, unlit
layout(location = 3) out vec4 out_emissive;  // RGBA32F: emitted radiance (unlit: the base colour)
layout(location = 4) out uvec2 out_dsf;      // RG32UI: floatBitsToUint(distance), id

void main() {
  uint slot = draw.material.z;
  if (any(notEqual(ivec2(gl_FragCoord.xy) & 1, INFERRED_SLOT_OFFSET(slot)))) discard;
  TransparentCoverage c = transparent_coverage();
  if (!c.visible) discard;
  SurfacePoint s = evaluate_material(c.m, c.i, c.base);
  out_albedo = vec4(s.base.rgb, 1.0);
  out_normal = vec4(s.n, 1.0);
  out_material = vec4(s.metallic, s.roughness, s.occlusion, s.unlit ? 1.0 : 0.0);
  out_emissive = vec4(s.emissive, 0.0);
  out_dsf = uvec2(floatBitsToUint(c.distance_m), inferred_id(draw.material.y, s.n));
}
