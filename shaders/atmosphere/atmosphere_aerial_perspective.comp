#version 460
// The aerial-perspective froxel volume of the fast sky path: for each froxel
// (screen x, screen y, distance slice; atmosphere/aerial_perspective.glsl) the
// in-scattering between the camera and the point at that distance along the
// froxel's view ray, and the transmittance between them, per channel, with the
// same Bruneton evaluation the full path runs per fragment. Rebuilt when the
// camera (position, orientation, projection, scene extent) or the sun changes.
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;
#include "shared/gpu_types.h"

// Storage buffers, not uniform buffers: see atmosphere/frame_blocks.glsl
// (passes/atmosphere/fast_sky_table_inputs.hpp binds them).
#define ATMOSPHERE_UNIFORMS_BINDING FAST_SKY_TABLE_BINDING_ATMOSPHERE
#define ATMOSPHERE_LIGHTING_BINDING FAST_SKY_TABLE_BINDING_LIGHTING
#include "atmosphere/frame_blocks.glsl"
layout(set = 0, binding = FAST_SKY_TABLE_BINDING_TRANSMITTANCE) uniform sampler2D transmittance_lut;
layout(set = 0, binding = FAST_SKY_TABLE_BINDING_SCATTERING) uniform sampler3D scattering_lut;
layout(set = 0, binding = FAST_SKY_TABLE_BINDING_SINGLE_MIE) uniform sampler3D single_mie_lut;
layout(set = 0, binding = AERIAL_PERSPECTIVE_BINDING_CAMERA) uniform Camera { CameraUniforms camera; };
layout(set = 0, binding = AERIAL_PERSPECTIVE_BINDING_INSCATTER, rgba32f) uniform writeonly image3D out_inscatter;
layout(set = 0, binding = AERIAL_PERSPECTIVE_BINDING_TRANSMITTANCE, rgba32f) uniform writeonly image3D out_transmittance;

#include "atmosphere/functions.glsl"
#include "atmosphere/aerial_perspective.glsl"

void main() {
  uvec3 size = uvec3(imageSize(out_inscatter));
  uvec3 texel = gl_GlobalInvocationID;
  if (any(greaterThanEqual(texel, size))) return;
  // Texel i sits on screen coordinate i / (n - 1): the frame's edges are texel centres.
  vec2 uv = vec2(texel.xy) / vec2(max(size.xy - 1u, uvec2(1u)));
  vec4 far_h = camera.inverse_view_projection * vec4(uv * 2.0 - 1.0, 0.5, 1.0);
  vec3 view_ray = normalize(far_h.xyz / far_h.w - camera.position.xyz);
  float d = froxel_slice_distance(float(texel.z), float(size.z), lighting.params.z);
  vec3 camera_km = lighting.camera_km.xyz;
  vec3 point_km = atmosphere_point_km(camera_km, camera.position.xyz, camera.position.xyz + view_ray * d);
  vec3 transmittance;
  vec3 inscatter = atmosphere_sky_radiance_to_point(transmittance_lut, scattering_lut, single_mie_lut, camera_km,
                                                    point_km, lighting.sun_direction.xyz, transmittance);
  imageStore(out_inscatter, ivec3(texel), vec4(inscatter, 1.0));
  imageStore(out_transmittance, ivec3(texel), vec4(transmittance, 1.0));
}
