#version 460
// Inferred lighting, lighting pass (lighting resolution, full-screen): every
// G-buffer texel a transparent surface wrote gets its fogged radiance as an
// affine function of the albedo, L(a) = intercept + a * slope per channel, so
// the material pass can apply its own full-resolution base colour as the
// paper's material pass does. Both come from the shared functions
// (transparency/surface_radiance.glsl: the sun, sky irradiance, specular and
// aerial perspective of every other technique and of the opaque pixels):
// the reflected radiance at the texel's albedo a and at a +- 0.5 gives the
// slope, exact where the BRDF is affine in the albedo (metallic 0 or 1) and
// exact at a itself for any metallic. Unlit: intercept S, slope T (the colour
// is the radiance). Empty texels get 0.
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
#include "shared/gpu_types.h"
#include "shared/lighting_types.h"
#include "common/brdf.glsl"

layout(set = 0, binding = INFERRED_LIGHTING_BINDING_CAMERA) uniform Camera { CameraUniforms camera; };
layout(set = 0, binding = INFERRED_LIGHTING_BINDING_ALBEDO) uniform sampler2D gbuffer_albedo;
layout(set = 0, binding = INFERRED_LIGHTING_BINDING_NORMAL) uniform sampler2D gbuffer_normal;
layout(set = 0, binding = INFERRED_LIGHTING_BINDING_MATERIAL) uniform sampler2D gbuffer_material;
layout(set = 0, binding = INFERRED_LIGHTING_BINDING_EMISSIVE) uniform sampler2D gbuffer_emissive;
layout(set = 0, binding = INFERRED_LIGHTING_BINDING_DSF) uniform usampler2D gbuffer_dsf;
layout(set = 0, binding = INFERRED_LIGHTING_BINDING_DEPTH) uniform sampler2D gbuffer_depth;

#define LIGHTING_READS_SHADOW
#ifdef TRANSPARENCY_ATMOSPHERE
#define LIGHTING_ATMOSPHERE
#define LIGHTING_READS_TRANSMITTANCE
#define LIGHTING_READS_SCATTERING  // the full-path tables: inferred lighting has no fast-path variant
#define LIGHTING_READS_IRRADIANCE
#include "common/lighting_environment.glsl"
#include "atmosphere/functions.glsl"
#include "atmosphere/surface_lighting.glsl"
#else
#include "common/plain_lighting.glsl"
#include "common/lighting_environment.glsl"
#endif

#include "transparency/surface_radiance.glsl"

layout(location = 0) in vec2 in_uv;
layout(location = 0) out vec4 out_intercept;  // RGBA32F: rgb fogged radiance at albedo 0
layout(location = 1) out vec4 out_slope;      // RGBA32F: rgb its change per unit albedo

void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  out_intercept = vec4(0.0);
  out_slope = vec4(0.0);
  if (texelFetch(gbuffer_dsf, texel, 0).y == 0u) return;
  // The G-buffer pass rasterized this texel's centre at this depth.
  vec2 ndc = (vec2(texel) + 0.5) / vec2(textureSize(gbuffer_dsf, 0)) * 2.0 - 1.0;
  vec4 world_h = camera.inverse_view_projection * vec4(ndc, texelFetch(gbuffer_depth, texel, 0).r, 1.0);
  vec3 world = world_h.xyz / world_h.w;
  vec4 material = texelFetch(gbuffer_material, texel, 0);  // metallic, roughness, occlusion, unlit
  vec3 transmittance;
  vec3 inscatter = aerial_perspective(world, transmittance);
  if (material.w > 0.5) {
    out_intercept = vec4(inscatter, 1.0);
    out_slope = vec4(transmittance, 1.0);
    return;
  }
  vec3 n = normalize(texelFetch(gbuffer_normal, texel, 0).xyz);
  vec3 a = texelFetch(gbuffer_albedo, texel, 0).rgb;
  vec3 b = mix(a + 0.5, a - 0.5, step(0.5, a));  // a second albedo 0.5 away, inside [0, 1]
  vec3 at_a = reflected_surface_radiance(world, n, a, material.x, material.y, material.z);
  vec3 at_b = reflected_surface_radiance(world, n, b, material.x, material.y, material.z);
  vec3 slope = (at_b - at_a) / (b - a);
  vec3 emitted = texelFetch(gbuffer_emissive, texel, 0).rgb;
  out_intercept = vec4((at_a - a * slope + emitted) * transmittance + inscatter, 1.0);
  out_slope = vec4(slope * transmittance, 1.0);
}
