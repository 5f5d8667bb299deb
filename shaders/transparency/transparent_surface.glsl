// The shading every transparency technique shares: a transparent fragment gets
// the opaque pixels' material evaluation (common/material.glsl) and lighting
// (plain, or the atmosphere's sun, sky irradiance and specular), then aerial
// perspective for its own distance. The result is premultiplied and already
// fogged, alpha * (T * L + S), which is exact under sorted "over" because the
// in-scattering of the gaps between layers telescopes (shared/notes: the
// composite equals sum_i P_i alpha_i (T_i c_i + S_i) + P_n+1 (fogged opaque)).
//
// Define TRANSPARENCY_ATMOSPHERE for the atmosphere variant, and also
// ATMOSPHERE_FAST_SKY for its fast sky path (aerial perspective from the froxel
// volume, atmosphere/aerial_perspective.glsl). Bindings (set 0): SCENE_BINDING_*
// and TRANSPARENT_BINDING_* (shared/bindings.h); the technique's own from
// TRANSPARENT_BINDING_FIRST_EXTRA on.
#ifndef SKYGLASS_TRANSPARENT_SURFACE_GLSL
#define SKYGLASS_TRANSPARENT_SURFACE_GLSL

#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
#include "shared/gpu_types.h"
#include "shared/lighting_types.h"
#include "common/brdf.glsl"

layout(set = 0, binding = SCENE_BINDING_CAMERA) uniform Camera { CameraUniforms camera; };
layout(set = 0, binding = SCENE_BINDING_MATERIALS) readonly buffer Materials { MaterialData materials[]; };
layout(set = 0, binding = SCENE_BINDING_TEXTURES + MATERIAL_SLOT_BASE_COLOR) uniform sampler2D base_color_texture;
layout(set = 0, binding = SCENE_BINDING_TEXTURES + MATERIAL_SLOT_METALLIC_ROUGHNESS) uniform sampler2D metallic_roughness_texture;
layout(set = 0, binding = SCENE_BINDING_TEXTURES + MATERIAL_SLOT_NORMAL) uniform sampler2D normal_texture;
layout(set = 0, binding = SCENE_BINDING_TEXTURES + MATERIAL_SLOT_OCCLUSION) uniform sampler2D occlusion_texture;
layout(set = 0, binding = SCENE_BINDING_TEXTURES + MATERIAL_SLOT_EMISSIVE) uniform sampler2D emissive_texture;
layout(push_constant) uniform Push { DrawConstants draw; };

#define LIGHTING_READS_SHADOW
#ifdef TRANSPARENCY_ATMOSPHERE
#define LIGHTING_ATMOSPHERE
#define LIGHTING_READS_TRANSMITTANCE
#define LIGHTING_READS_IRRADIANCE
#ifdef ATMOSPHERE_FAST_SKY
#define LIGHTING_READS_AERIAL_FROXELS  // aerial perspective from the froxels
#else
#define LIGHTING_READS_SCATTERING      // aerial perspective from the scattering tables
#endif
#include "common/lighting_environment.glsl"
#include "atmosphere/functions.glsl"
#include "atmosphere/surface_lighting.glsl"
#else
#include "common/plain_lighting.glsl"
#include "common/lighting_environment.glsl"
#endif

#include "common/material.glsl"
#include "transparency/surface_radiance.glsl"

layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec3 in_tangent;
layout(location = 2) in vec3 in_bitangent;
layout(location = 3) in vec4 in_color;
layout(location = 4) in vec3 in_world;
layout(location = 5) in vec4 in_slot_uv[3];
layout(location = 8) flat in uint in_textured;

// Coverage of a transparent fragment: what every technique needs before (or
// instead of) lighting it.
struct TransparentCoverage {
  MaterialData m;
  MaterialInputs i;
  vec4 base;         // linear base colour x COLOR_0
  float alpha;
  float distance_m;  // from the camera centre: the sort key of every technique
  bool visible;      // false: alpha 0 or cut by a kept MASK cutoff; store nothing
};

TransparentCoverage transparent_coverage() {
  TransparentCoverage c;
  c.m = materials[draw.material.x];
  c.i = MaterialInputs(in_normal, in_slot_uv, in_tangent, in_bitangent, in_color, gl_FrontFacing, in_textured);
  c.base = material_base_color(c.m, c.i);
  c.alpha = clamp(c.base.a, 0.0, 1.0);
  c.distance_m = length(camera.position.xyz - in_world);
  // A transmission material that was MASK keeps its cutoff (params2.w > 0).
  c.visible = c.alpha > 0.0 && !(c.m.params2.w > 0.0 && c.base.a < c.m.params2.w);
  return c;
}

// A shaded transparent fragment.
struct TransparentFragment {
  vec4 premultiplied;  // rgb: alpha * (T * L + S); a: alpha
  float distance_m;    // from the camera centre: the sort key of every technique
  bool visible;        // false: alpha 0 or cut by a kept MASK cutoff; store nothing
};

TransparentFragment shade_transparent_fragment() {
  TransparentCoverage c = transparent_coverage();
  TransparentFragment f;
  f.distance_m = c.distance_m;
  f.visible = c.visible;
  if (!f.visible) {
    f.premultiplied = vec4(0.0);
    return f;
  }
  SurfacePoint s = evaluate_material(c.m, c.i, c.base);
  vec3 radiance = fogged_surface_radiance(in_world, s.n, s.base.rgb, s.metallic, s.roughness, s.occlusion, s.emissive,
                                          s.unlit);
  f.premultiplied = vec4(radiance * c.alpha, c.alpha);
  return f;
}

#endif
