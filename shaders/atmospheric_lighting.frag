#version 460
// Deferred atmospheric lighting, the seed paper's equation 1 per pixel:
//   L = (L_direct + L_reflected) * T(camera, point) + L_inscattered(camera, point)
// L_direct: the sun through the atmosphere's transmittance (sun disc fraction
// above the horizon included); L_reflected: sky irradiance from the irradiance
// LUT; L_inscattered: aerial perspective. Background pixels get the sky and the
// sun disc; rays that hit the planet beyond the scene see its ground (albedo of
// the atmosphere parameters). Output is spectral radiance (W m^-2 sr^-1 nm^-1 at
// 680/550/440 nm) and the distance to the camera in metres.
// Compiled as five variants (shaders/CMakeLists.txt). With ATMOSPHERE_FAST_SKY
// defined (the fast sky path, docs/fast-sky-path.md) background pixels read the
// per-frame sky-view LUT and surfaces the froxel volume instead of evaluating the
// 4D tables per pixel.
// The pass draws twice, with the G-buffer depth bound read-only as the depth
// attachment: the depth test picks each draw's pixels, so with
// ATMOSPHERE_LIGHTING_SURFACES or ATMOSPHERE_LIGHTING_BACKGROUND defined
// `background` is a compile-time constant and the other kind's code folds away (the
// full path's background draw runs this whole body: see the pass). On lavapipe a
// failed early depth test is the only thing that skips a group of pixels; a branch
// runs both of its sides (docs/lighting-cost.md).
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
#include "shared/gpu_types.h"
#include "shared/lighting_types.h"
#include "common/brdf.glsl"

layout(set = 0, binding = OPAQUE_LIGHTING_BINDING_CAMERA) uniform Camera { CameraUniforms camera; };
#define LIGHTING_ATMOSPHERE
#define LIGHTING_READS_TRANSMITTANCE
#define LIGHTING_READS_SCATTERING
#define LIGHTING_READS_IRRADIANCE
#define LIGHTING_READS_SHADOW
#ifdef ATMOSPHERE_FAST_SKY
#define LIGHTING_READS_SKY_VIEW
#define LIGHTING_READS_AERIAL_FROXELS
#endif
#include "common/lighting_environment.glsl"
layout(set = 0, binding = OPAQUE_LIGHTING_BINDING_ALBEDO) uniform sampler2D gbuffer_albedo;
layout(set = 0, binding = OPAQUE_LIGHTING_BINDING_NORMAL) uniform sampler2D gbuffer_normal;
layout(set = 0, binding = OPAQUE_LIGHTING_BINDING_MATERIAL) uniform sampler2D gbuffer_material;
layout(set = 0, binding = OPAQUE_LIGHTING_BINDING_DEPTH) uniform sampler2D gbuffer_depth;
layout(set = 0, binding = OPAQUE_LIGHTING_BINDING_EMISSIVE) uniform sampler2D gbuffer_emissive;

#include "atmosphere/functions.glsl"
#include "atmosphere/surface_lighting.glsl"
#include "atmosphere/background.glsl"
#include "atmosphere/aerial_perspective.glsl"
#include "atmosphere/sky_view.glsl"

#if defined(ATMOSPHERE_LIGHTING_BACKGROUND) || defined(ATMOSPHERE_LIGHTING_SURFACES)
// The depth test must run before the shader so that a group it fails is not shaded.
layout(early_fragment_tests) in;
#endif

layout(location = 0) in vec2 in_uv;
layout(location = 0) out vec4 out_radiance;  // RGBA32F spectral radiance
layout(location = 1) out float out_distance; // R32F metres; +inf for sky

// `sun_visibility`: the sun's shadow (1 = lit).
vec3 shade_surface(vec3 p_km, vec3 n, vec3 v, vec3 albedo, float metallic, float roughness, float occlusion,
                   float sun_visibility) {
  vec3 sun = lighting.sun_direction.xyz;
  return atmosphere_surface_radiance_given(p_km, n, v, sun, albedo, metallic, roughness, occlusion,
                                           atmosphere_sun_transmittance(transmittance_lut, p_km, sun) * sun_visibility);
}

// The sun disc with Neckel & Labs-style limb darkening (u = 0.6, linear law).
vec3 sun_disc(vec3 view_ray, vec3 transmittance_to_top) {
  float cos_angle = dot(view_ray, lighting.sun_direction.xyz);
  if (lighting.params.x == 0.0 || cos_angle < lighting.sun_direction.w) return vec3(0.0);
  float angular_radius = acos(lighting.sun_direction.w);
  float t = clamp(acos(clamp(cos_angle, -1.0, 1.0)) / max(angular_radius, 1e-6), 0.0, 1.0);
  float mu = sqrt(max(1.0 - t * t, 0.0));
  // Normalized so the disc's mean radiance stays the solar radiance: mean of (1 - u(1 - mu)) is 1 - u/3.
  float darkening = lighting.params.y != 0.0 ? (1.0 - 0.6 * (1.0 - mu)) / (1.0 - 0.6 / 3.0) : 1.0;
  return atmosphere_solar_radiance() * transmittance_to_top * darkening;
}

// This fragment's G-buffer pixel as a ray from the camera: both sky paths start here.
struct PixelRay {
  ivec2 pixel;
  bool background;  // depth 1: nothing drawn
  vec3 world;       // the surface point, or (background) any point along the ray
  float distance_m; // camera to `world`
  vec3 v;           // towards the camera
  vec3 view_ray;    // from the camera
};

PixelRay pixel_ray() {
  PixelRay r;
  r.pixel = ivec2(gl_FragCoord.xy);
#if defined(ATMOSPHERE_LIGHTING_BACKGROUND)
  // The background draw: the depth test passed only where nothing was drawn.
  r.background = true;
#elif defined(ATMOSPHERE_LIGHTING_SURFACES)
  // The surface draw: the depth test passed only where the G-buffer holds a surface.
  r.background = false;
#else
  r.background = texelFetch(gbuffer_depth, r.pixel, 0).r >= 1.0;
#endif
  vec2 ndc = (vec2(r.pixel) + 0.5) * camera.viewport.zw * 2.0 - 1.0;
  // The pixel's centre ray from the camera (camera-relative, exact far from the
  // origin). A surface lies at the G-buffer's distance along it (exact, unlike
  // the depth buffer); for a background pixel any point along the ray serves.
  vec4 ray_h = camera.inverse_view_projection_from_camera * vec4(ndc, 0.5, 1.0);
  vec3 offset = ray_h.xyz / ray_h.w;
  r.view_ray = normalize(offset);
  if (!r.background) offset = r.view_ray * texelFetch(gbuffer_emissive, r.pixel, 0).a;
  r.world = camera.position.xyz + offset;
  r.distance_m = length(offset);
  r.v = -offset / max(r.distance_m, 1e-6);
  return r;
}

#ifdef ATMOSPHERE_FAST_SKY
// Fast path, one code path for every pixel as on the full path (below): background
// pixels read the sky-view LUT (one 2D sample), surfaces the froxels (two 3D
// samples) and the irradiance LUT, and one transmittance lookup serves both the
// sun disc of a sky pixel (to the top along the view ray) and the sunlight on a
// surface (to the top along the sun ray from it).
void main() {
  PixelRay ray = pixel_ray();
  ivec2 pixel = ray.pixel;
  bool background = ray.background;
  vec3 world = ray.world, v = ray.v, view_ray = ray.view_ray;
  float distance_m = ray.distance_m;
  vec3 camera_km = lighting.camera_km.xyz;
  vec3 sun = lighting.sun_direction.xyz;
  // A background ray that reaches the planet beyond the scene sees its ground (in
  // the sky-view LUT's lower half); only the others get the sun disc.
  bool ground = atmosphere_ray_reaches_ground(camera_km, view_ray);
  bool sky = background && !ground;
  vec3 point_km = atmosphere_point_km(camera_km, camera.position.xyz, world);

  float r_sun, mu_sun;
  bool sun_ray_inside = atmosphere_sun_ray(point_km, sun, r_sun, mu_sun);
  float r_camera = clamp_radius(length(camera_km));
  float mu_view = clamp_cosine(dot(camera_km, view_ray) / r_camera);
  vec3 to_top = transmittance_to_top(transmittance_lut, sky ? r_camera : r_sun, sky ? mu_view : mu_sun);
  vec3 sun_transmittance = sun_ray_inside ? to_top * sun_disc_above_horizon(r_sun, mu_sun) : vec3(1.0);

  vec3 albedo = texelFetch(gbuffer_albedo, pixel, 0).rgb;
  vec3 n = normalize(texelFetch(gbuffer_normal, pixel, 0).xyz);
  sun_transmittance *= background ? 1.0 : sun_shadow(world, n);
  vec4 material = texelFetch(gbuffer_material, pixel, 0);  // metallic, roughness, occlusion, unlit
  vec3 emitted = texelFetch(gbuffer_emissive, pixel, 0).rgb;
  vec3 surface = atmosphere_surface_radiance_given(point_km, n, v, sun, albedo, material.x, material.y, material.z,
                                                   sun_transmittance);
  surface = surface * (1.0 - material.w) + emitted;
  vec3 transmittance;
  vec3 inscatter = surface_aerial_perspective(camera_km, point_km, sun, (vec2(pixel) + 0.5) * camera.viewport.zw,
                                              distance_m, transmittance);

  SkyViewFrame frame = sky_view_frame(camera_km, sun);
  vec3 sky_view = texture(sky_view_lut, sky_view_uv(frame, view_ray, ground, vec2(textureSize(sky_view_lut, 0)))).rgb;
  vec3 radiance = background ? sky_view + (sky ? sun_disc(view_ray, to_top) : vec3(0.0))
                             : surface * transmittance + inscatter;
  out_radiance = vec4(radiance, 1.0);
  out_distance = background ? 1.0 / 0.0 : distance_m;
}
#else
// Full path. Every pixel is one ray from the camera that ends on a G-buffer surface,
// on the planet's ground beyond the scene (a background pixel whose ray reaches it),
// or leaves the atmosphere (sky). All three run the same instructions with their
// inputs selected per pixel, and read the 4D tables once (eight 3D samples): on
// lavapipe both sides of a divergent branch run for every pixel of a SIMD group,
// so a sky branch next to a surface branch cost their sum, 20 3D samples a pixel
// (docs/lighting-cost.md).
void main() {
  PixelRay ray = pixel_ray();
  ivec2 pixel = ray.pixel;
  bool background = ray.background;
  vec3 world = ray.world, v = ray.v, view_ray = ray.view_ray;
  float distance_m = ray.distance_m;
  vec3 camera_km = lighting.camera_km.xyz;
  vec3 sun = lighting.sun_direction.xyz;
  // A background ray that reaches the planet beyond the scene sees its ground (the
  // atmosphere's ground albedo); only the others see the sky and the sun disc.
  bool ground = background && atmosphere_ray_reaches_ground(camera_km, view_ray);
  bool sky = background && !ground;

  vec3 gbuffer_albedo_value = texelFetch(gbuffer_albedo, pixel, 0).rgb;
  vec3 gbuffer_normal_value = texelFetch(gbuffer_normal, pixel, 0).xyz;
  vec4 gbuffer_material_value = texelFetch(gbuffer_material, pixel, 0);  // metallic, roughness, occlusion, unlit
  vec3 gbuffer_emitted_value = texelFetch(gbuffer_emissive, pixel, 0).rgb;

  vec3 end_km = background ? atmosphere_ground_point(camera_km, view_ray)
                           : atmosphere_point_km(camera_km, camera.position.xyz, world);
  vec3 albedo = background ? atmosphere.ground_albedo.rgb : gbuffer_albedo_value;
  vec3 n = normalize(background ? end_km : gbuffer_normal_value);
  vec4 material = background ? vec4(0.0, 1.0, 1.0, 0.0) : gbuffer_material_value;
  vec3 emitted = background ? vec3(0.0) : gbuffer_emitted_value;
  vec3 surface = shade_surface(end_km, n, background ? -view_ray : v, albedo, material.x, material.y, material.z,
                               background ? 1.0 : sun_shadow(world, n));
  surface = surface * (1.0 - material.w) + emitted;

  vec3 transmittance;
  vec3 inscatter = atmosphere_inscatter_along(transmittance_lut, scattering_lut, single_mie_lut, camera_km,
                                              sky ? view_ray : normalize(end_km - camera_km), end_km, sky, sun,
                                              transmittance);
  vec3 radiance = sky ? inscatter + sun_disc(view_ray, transmittance) : surface * transmittance + inscatter;
  out_radiance = vec4(radiance, 1.0);
  out_distance = background ? 1.0 / 0.0 : distance_m;
}
#endif
