#version 460
// Depth only; MASK materials discard where their coverage is below the cutoff,
// so foliage and fences cast cut-out shadows (the G-buffer's alpha test,
// gbuffer.frag). The OPAQUE variant compiles the test out.
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
#include "shared/gpu_types.h"

layout(set = 0, binding = SHADOW_CASTER_BINDING_MATERIALS) readonly buffer Materials { MaterialData materials[]; };
layout(set = 0, binding = SHADOW_CASTER_BINDING_BASE_COLOR) uniform sampler2D base_color_texture;
layout(push_constant) uniform Push { DrawConstants draw; };

layout(constant_id = 0) const bool k_alpha_test = true;

layout(location = 0) in vec2 in_base_uv;
layout(location = 1) in float in_alpha;
layout(location = 2) flat in uint in_textured;

void main() {
  if (!k_alpha_test) return;
  MaterialData m = materials[draw.material.x];
  float alpha = in_alpha;
  // A uniform branch per draw (flat input): the implicit derivatives inside are defined.
  if ((in_textured & (1u << MATERIAL_SLOT_BASE_COLOR)) != 0u) alpha *= texture(base_color_texture, in_base_uv).a;
  if (m.params.w == 1.0 && alpha < m.params.z) discard;
}
