// Plain lighting (one directional sun + constant ambient), the cost baseline:
// shared by the deferred pass and the transparency passes so an opaque pixel
// and a transparent fragment of the same material get the same radiance.
// Needs common/brdf.glsl and shared/gpu_types.h included first.
#ifndef SKYGLASS_PLAIN_LIGHTING_GLSL
#define SKYGLASS_PLAIN_LIGHTING_GLSL

// Radiance leaving a surface towards `v`; `occlusion` darkens the ambient term
// only, `sun_visibility` (the sun's shadow, 1 = lit) the sun's term only.
vec3 plain_surface_radiance(PlainLightingUniforms l, vec3 albedo, vec3 n, vec3 v, float metallic, float roughness,
                            float occlusion, float sun_visibility) {
  SurfaceBrdf brdf = make_surface_brdf(albedo, metallic, roughness);
  vec3 radiance = evaluate_brdf(brdf, n, v, l.sun_direction.xyz) * (l.sun_illuminance.rgb * sun_visibility);
  return radiance + brdf.diffuse_color * l.ambient.rgb * occlusion;
}

#endif
