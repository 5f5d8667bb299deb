// Aerial perspective of a surface point: the in-scattering between camera and
// point and the transmittance between them. The full path evaluates the
// Bruneton difference S(camera) - T S(point) per fragment (four 4D lookups,
// eight 3D samples); with ATMOSPHERE_FAST_SKY defined it reads the per-frame
// froxel volume of passes/atmosphere/aerial_perspective_node (two 3D samples).
//
// Froxels: x, y follow the screen (texel i on screen coordinate i / (n - 1), so
// the frame's edges are texel centres), z the distance along the texel's view
// ray, slice k at d_k = far * ((k + 1) / depth)^2 (squared spacing: dense near
// the camera, far = the scene's extent). Between two slices the coordinate is
// made linear in distance, so the hardware's trilinear filter interpolates in
// metres; before slice 0 the values fade to (0, T = 1) at the camera.
// Full path needs: atmosphere/functions.glsl, samplers transmittance_lut,
// scattering_lut, single_mie_lut. Fast path: sampler3D aerial_inscatter_lut,
// aerial_transmittance_lut and the lighting uniforms (params.z = far in metres).
#ifndef SKYGLASS_ATMOSPHERE_AERIAL_PERSPECTIVE_GLSL
#define SKYGLASS_ATMOSPHERE_AERIAL_PERSPECTIVE_GLSL

// Distance in metres of froxel slice k (k may be fractional).
float froxel_slice_distance(float k, float depth_slices, float far_m) {
  float x = (k + 1.0) / depth_slices;
  return far_m * x * x;
}

#ifdef ATMOSPHERE_FAST_SKY
vec3 froxel_aerial_perspective(vec2 screen_uv, float distance_m, float far_m, out vec3 transmittance_out) {
  vec3 size = vec3(textureSize(aerial_inscatter_lut, 0));
  float w = sqrt(max(distance_m, 0.0) / far_m) * size.z - 1.0;  // slice coordinate
  float k = clamp(floor(w), 0.0, size.z - 2.0);
  float d0 = froxel_slice_distance(k, size.z, far_m), d1 = froxel_slice_distance(k + 1.0, size.z, far_m);
  float slice = w < 0.0 ? 0.0 : k + clamp((distance_m - d0) / (d1 - d0), 0.0, 1.0);
  vec2 xy = (screen_uv * (size.xy - 1.0) + 0.5) / size.xy;
  vec3 coord = vec3(xy, (slice + 0.5) / size.z);
  vec3 inscatter = texture(aerial_inscatter_lut, coord).rgb;
  vec3 transmittance = texture(aerial_transmittance_lut, coord).rgb;
  // In front of slice 0: in-scatter grows about linearly from the camera.
  float fade = w < 0.0 ? clamp(distance_m / froxel_slice_distance(0.0, size.z, far_m), 0.0, 1.0) : 1.0;
  transmittance_out = mix(vec3(1.0), transmittance, fade);
  return inscatter * fade;
}
#endif

// What the lighting calls for a surface at point_km, distance_m from the camera,
// seen at screen_uv (0..1 over the rendered view).
vec3 surface_aerial_perspective(vec3 camera_km, vec3 point_km, vec3 sun, vec2 screen_uv, float distance_m,
                                out vec3 transmittance_out) {
#ifdef ATMOSPHERE_FAST_SKY
  return froxel_aerial_perspective(screen_uv, distance_m, lighting.params.z, transmittance_out);
#else
  return atmosphere_sky_radiance_to_point(transmittance_lut, scattering_lut, single_mie_lut, camera_km, point_km, sun,
                                          transmittance_out);
#endif
}

#endif
