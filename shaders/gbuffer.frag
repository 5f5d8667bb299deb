#version 460
// G-buffer fragment stage: writes base colour, world normal and material parameters.
#extension GL_GOOGLE_include_directive : require
#include "shared/gpu_types.h"

layout(set = 0, binding = 1) readonly buffer Materials { MaterialData materials[]; };
layout(set = 0, binding = 2) uniform sampler2D base_color_texture;
layout(push_constant) uniform Push { DrawConstants draw; };

layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec2 in_uv;

layout(location = 0) out vec4 out_albedo;    // RGBA8_SRGB: linear base colour, a = 1
layout(location = 1) out vec4 out_normal;    // RGBA16F: world normal, a = 1 marks geometry
layout(location = 2) out vec4 out_material;  // RGBA8: metallic, roughness, 0, 0

void main() {
  MaterialData m = materials[draw.material.x];
  vec4 base = m.base_color_factor;
  if (m.flags.x != 0u) base *= texture(base_color_texture, in_uv);
  if (m.params.w == 1.0 && base.a < m.params.z) discard;  // alphaMode MASK

  vec3 n = normalize(in_normal);
  // Double-sided surfaces are lit from the side the camera sees (glTF spec 3.9.5).
  if (!gl_FrontFacing && m.flags.y != 0u) n = -n;

  out_albedo = vec4(base.rgb, 1.0);
  out_normal = vec4(n, 1.0);
  out_material = vec4(m.params.x, m.params.y, 0.0, 0.0);
}
