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
// volume, atmosphere/aerial_perspective.glsl). Bindings (set 0):
//   0 CameraUniforms (vertex + fragment)   1 MaterialData[]   2..6 material textures
//   7 PlainLightingUniforms or AtmosphericLightingUniforms
//   8 AtmosphereUniforms, 9 transmittance, 10 scattering, 11 single Mie, 12 irradiance (atmosphere only;
//     the fast sky path binds the froxels' in-scatter at 10 and transmittance at 11 instead)
//   13 and up: the technique's own.
#ifndef SKYGLASS_TRANSPARENT_SURFACE_GLSL
#define SKYGLASS_TRANSPARENT_SURFACE_GLSL

#extension GL_GOOGLE_include_directive : require
#include "shared/gpu_types.h"
#include "shared/lighting_types.h"
#include "common/brdf.glsl"

layout(set = 0, binding = 0) uniform Camera { CameraUniforms camera; };
layout(set = 0, binding = 1) readonly buffer Materials { MaterialData materials[]; };
layout(set = 0, binding = 2) uniform sampler2D base_color_texture;
layout(set = 0, binding = 3) uniform sampler2D metallic_roughness_texture;
layout(set = 0, binding = 4) uniform sampler2D normal_texture;
layout(set = 0, binding = 5) uniform sampler2D occlusion_texture;
layout(set = 0, binding = 6) uniform sampler2D emissive_texture;
layout(push_constant) uniform Push { DrawConstants draw; };

#ifdef TRANSPARENCY_ATMOSPHERE
#include "shared/atmosphere_types.h"
layout(set = 0, binding = 7) uniform Lighting { AtmosphericLightingUniforms lighting; };
layout(std140, set = 0, binding = 8) uniform AtmosphereBlock { AtmosphereUniforms atmosphere; };
layout(set = 0, binding = 9) uniform sampler2D transmittance_lut;
#ifdef ATMOSPHERE_FAST_SKY
layout(set = 0, binding = 10) uniform sampler3D aerial_inscatter_lut;
layout(set = 0, binding = 11) uniform sampler3D aerial_transmittance_lut;
#else
layout(set = 0, binding = 10) uniform sampler3D scattering_lut;
layout(set = 0, binding = 11) uniform sampler3D single_mie_lut;
#endif
layout(set = 0, binding = 12) uniform sampler2D irradiance_lut;
#include "atmosphere/functions.glsl"
#include "atmosphere/surface_lighting.glsl"
#include "atmosphere/aerial_perspective.glsl"
#else
#include "common/plain_lighting.glsl"
layout(set = 0, binding = 7) uniform Lighting { PlainLightingUniforms lighting; };
#endif

#include "common/material.glsl"

layout(location = 0) in vec3 in_normal;
layout(location = 1) in vec2 in_uv;
layout(location = 2) in vec2 in_uv1;
layout(location = 3) in vec3 in_tangent;
layout(location = 4) in vec3 in_bitangent;
layout(location = 5) in vec4 in_color;
layout(location = 6) in vec3 in_world;

// A shaded transparent fragment.
struct TransparentFragment {
  vec4 premultiplied;  // rgb: alpha * (T * L + S); a: alpha
  float distance_m;    // from the camera centre: the sort key of every technique
  bool visible;        // false: alpha 0 or cut by a kept MASK cutoff; store nothing
};

TransparentFragment shade_transparent_fragment() {
  TransparentFragment f;
  MaterialData m = materials[draw.material.x];
  MaterialInputs i = MaterialInputs(in_normal, in_uv, in_uv1, in_tangent, in_bitangent, in_color, gl_FrontFacing);
  vec4 base = material_base_color(m, i);
  float alpha = clamp(base.a, 0.0, 1.0);
  vec3 to_camera = camera.position.xyz - in_world;
  f.distance_m = length(to_camera);
  // A transmission material that was MASK keeps its cutoff (params2.w > 0).
  f.visible = alpha > 0.0 && !(m.params2.w > 0.0 && base.a < m.params2.w);
  if (!f.visible) {
    f.premultiplied = vec4(0.0);
    return f;
  }
  SurfacePoint s = evaluate_material(m, i, base);
  vec3 v = to_camera / max(f.distance_m, 1e-6);
#ifdef TRANSPARENCY_ATMOSPHERE
  vec3 sun = lighting.sun_direction.xyz;
  vec3 point_km = atmosphere_point_km(lighting.camera_km.xyz, camera.position.xyz, in_world);
  vec3 radiance = s.unlit ? s.emissive
                          : atmosphere_surface_radiance(point_km, s.n, v, sun, s.base.rgb, s.metallic, s.roughness,
                                                        s.occlusion) + s.emissive;
  vec3 transmittance;
  vec3 inscatter = surface_aerial_perspective(lighting.camera_km.xyz, point_km, sun, gl_FragCoord.xy * camera.viewport.zw,
                                              f.distance_m, transmittance);
  radiance = radiance * transmittance + inscatter;
#else
  vec3 radiance = s.unlit ? s.emissive
                          : plain_surface_radiance(lighting, s.base.rgb, s.n, v, s.metallic, s.roughness, s.occlusion) +
                                s.emissive;
#endif
  f.premultiplied = vec4(radiance * alpha, alpha);
  return f;
}

#endif
