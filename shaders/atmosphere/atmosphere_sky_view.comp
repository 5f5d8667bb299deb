#version 460
// The sky-view LUT of the fast sky path: the background radiance (sky, or the
// planet's ground beyond the scene; no sun disc) of each direction in the
// parameterization of atmosphere/sky_view.glsl, seen from the camera, computed
// per texel with the same functions the full path calls per pixel. Rebuilt when
// the camera position or the sun moves; view direction does not matter.
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
layout(local_size_x = 8, local_size_y = 8) in;
#include "common/brdf.glsl"

// Storage buffers, not uniform buffers: see atmosphere/frame_blocks.glsl
// (passes/atmosphere/fast_sky_table_inputs.hpp binds them).
#define ATMOSPHERE_UNIFORMS_BINDING FAST_SKY_TABLE_BINDING_ATMOSPHERE
#define ATMOSPHERE_LIGHTING_BINDING FAST_SKY_TABLE_BINDING_LIGHTING
#include "atmosphere/frame_blocks.glsl"
layout(set = 0, binding = FAST_SKY_TABLE_BINDING_TRANSMITTANCE) uniform sampler2D transmittance_lut;
layout(set = 0, binding = FAST_SKY_TABLE_BINDING_SCATTERING) uniform sampler3D scattering_lut;
layout(set = 0, binding = FAST_SKY_TABLE_BINDING_SINGLE_MIE) uniform sampler3D single_mie_lut;
layout(set = 0, binding = FAST_SKY_TABLE_BINDING_IRRADIANCE) uniform sampler2D irradiance_lut;
layout(set = 0, binding = SKY_VIEW_BINDING_OUT, rgba32f) uniform writeonly image2D out_sky_view;

#include "atmosphere/functions.glsl"
#include "atmosphere/surface_lighting.glsl"
#include "atmosphere/background.glsl"
#include "atmosphere/sky_view.glsl"

void main() {
  uvec2 size = uvec2(imageSize(out_sky_view));
  uvec2 texel = gl_GlobalInvocationID.xy;
  if (texel.x >= size.x || texel.y >= size.y) return;
  vec3 camera_km = lighting.camera_km.xyz;
  vec3 sun = lighting.sun_direction.xyz;
  SkyViewFrame frame = sky_view_frame(camera_km, sun);
  bool ground;
  vec3 view_ray = sky_view_direction(frame, texel, size, ground);
  vec3 transmittance;
  vec3 radiance = atmosphere_background_radiance(camera_km, view_ray, sun, ground, transmittance);
  imageStore(out_sky_view, ivec2(texel), vec4(max(radiance, vec3(0.0)), 1.0));
}
