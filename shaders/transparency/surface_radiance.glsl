// Fogged radiance a resolved surface point sends to the camera, with the same
// lighting as an opaque pixel: plain (common/plain_lighting.glsl), or the
// atmosphere's sun, sky irradiance and specular (atmosphere/surface_lighting.glsl)
// followed by aerial perspective for the point's own distance, T * L + S.
// Shared by the transparent fragments of every technique
// (transparent_surface.glsl) and by the inferred technique's lighting pass,
// which evaluates the parts per G-buffer texel instead of per fragment.
// Before including: `camera` (CameraUniforms), `lighting` (PlainLightingUniforms,
// or AtmosphericLightingUniforms with TRANSPARENCY_ATMOSPHERE, whose LUT samplers
// and functions must be included too), the sun's shadow (LIGHTING_READS_SHADOW)
// and common/brdf.glsl.
#ifndef SKYGLASS_SURFACE_RADIANCE_GLSL
#define SKYGLASS_SURFACE_RADIANCE_GLSL

// Reflected (not emitted) radiance of a lit surface at `world` towards the camera, before aerial perspective.
vec3 reflected_surface_radiance(vec3 world, vec3 n, vec3 albedo, float metallic, float roughness, float occlusion) {
  vec3 to_camera = camera.position.xyz - world;
  vec3 v = to_camera / max(length(to_camera), 1e-6);
#ifdef TRANSPARENCY_ATMOSPHERE
  vec3 point_km = atmosphere_point_km(lighting.camera_km.xyz, camera.position.xyz, world);
  vec3 sun = lighting.sun_direction.xyz;
  return atmosphere_surface_radiance_given(point_km, n, v, sun, albedo, metallic, roughness, occlusion,
                                           atmosphere_sun_transmittance(transmittance_lut, point_km, sun) *
                                               sun_shadow(world, n));
#else
  return plain_surface_radiance(lighting, albedo, n, v, metallic, roughness, occlusion, sun_shadow(world, n));
#endif
}

#ifdef TRANSPARENCY_ATMOSPHERE
#include "atmosphere/aerial_perspective.glsl"
#endif

// Aerial perspective between the camera and `world`: returns the in-scattered
// radiance S, sets the transmittance T (plain lighting: no atmosphere, S 0, T 1).
// With ATMOSPHERE_FAST_SKY it reads the froxel volume at this fragment's screen
// position, so only a fragment shader drawn at the output resolution may use it.
vec3 aerial_perspective(vec3 world, out vec3 transmittance) {
#ifdef TRANSPARENCY_ATMOSPHERE
  vec3 point_km = atmosphere_point_km(lighting.camera_km.xyz, camera.position.xyz, world);
  return surface_aerial_perspective(lighting.camera_km.xyz, point_km, lighting.sun_direction.xyz,
                                    gl_FragCoord.xy * camera.viewport.zw, length(camera.position.xyz - world),
                                    transmittance);
#else
  transmittance = vec3(1.0);
  return vec3(0.0);
#endif
}

// `emissive` is the emitted radiance; an unlit surface (KHR_materials_unlit)
// carries its colour there and skips lighting.
vec3 fogged_surface_radiance(vec3 world, vec3 n, vec3 albedo, float metallic, float roughness, float occlusion,
                             vec3 emissive, bool unlit) {
  vec3 radiance = unlit ? emissive
                        : reflected_surface_radiance(world, n, albedo, metallic, roughness, occlusion) + emissive;
  vec3 transmittance;
  vec3 inscatter = aerial_perspective(world, transmittance);
  return radiance * transmittance + inscatter;
}

#endif
