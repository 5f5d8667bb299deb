#version 460
// Plain deferred lighting: one directional sun plus constant ambient. This is the
// baseline mode that the atmospheric lighting's cost is measured against.
// Reads the G-buffer and depth; writes linear HDR radiance and the view distance.
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
#include "shared/gpu_types.h"
#include "common/brdf.glsl"
#include "common/plain_lighting.glsl"

#define LIGHTING_READS_SHADOW
#include "common/lighting_environment.glsl"

layout(set = 0, binding = OPAQUE_LIGHTING_BINDING_CAMERA) uniform Camera { CameraUniforms camera; };
layout(set = 0, binding = OPAQUE_LIGHTING_BINDING_ALBEDO) uniform sampler2D gbuffer_albedo;
layout(set = 0, binding = OPAQUE_LIGHTING_BINDING_NORMAL) uniform sampler2D gbuffer_normal;
layout(set = 0, binding = OPAQUE_LIGHTING_BINDING_MATERIAL) uniform sampler2D gbuffer_material;
layout(set = 0, binding = OPAQUE_LIGHTING_BINDING_DEPTH) uniform sampler2D gbuffer_depth;
layout(set = 0, binding = OPAQUE_LIGHTING_BINDING_EMISSIVE) uniform sampler2D gbuffer_emissive;

layout(location = 0) in vec2 in_uv;
layout(location = 0) out vec4 out_radiance;  // RGBA32F linear
layout(location = 1) out float out_distance; // R32F metres from the camera; +inf for sky

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  float depth = texelFetch(gbuffer_depth, pixel, 0).r;
  if (depth >= 1.0) {
    out_radiance = vec4(lighting.sky_color.rgb, 1.0);
    out_distance = 1.0 / 0.0;
    return;
  }
  // The pixel's centre ray, and the surface's distance along it from the G-buffer.
  vec2 ndc = (vec2(pixel) + 0.5) * camera.viewport.zw * 2.0 - 1.0;
  vec4 ray_h = camera.inverse_view_projection_from_camera * vec4(ndc, 0.5, 1.0);
  vec3 ray = normalize(ray_h.xyz / ray_h.w);
  float distance_m = texelFetch(gbuffer_emissive, pixel, 0).a;
  vec3 to_camera = -ray * distance_m;

  vec3 albedo = texelFetch(gbuffer_albedo, pixel, 0).rgb;
  vec3 n = normalize(texelFetch(gbuffer_normal, pixel, 0).xyz);
  vec4 material = texelFetch(gbuffer_material, pixel, 0);  // metallic, roughness, occlusion, unlit
  vec3 v = to_camera / max(distance_m, 1e-6);
  vec3 world = camera.position.xyz - to_camera;
  vec3 radiance =
      plain_surface_radiance(lighting, albedo, n, v, material.x, material.y, material.z, sun_shadow(world, n));
  // Unlit surfaces (KHR_materials_unlit) carry their colour in the emissive target.
  radiance = radiance * (1.0 - material.w) + texelFetch(gbuffer_emissive, pixel, 0).rgb;

  out_radiance = vec4(radiance, 1.0);
  out_distance = distance_m;
}
