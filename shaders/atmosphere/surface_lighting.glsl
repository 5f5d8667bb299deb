// Atmospheric surface lighting, shared by the deferred atmospheric pass and the
// transparency passes: the sun through the transmittance LUT and the sky's
// irradiance from the irradiance LUT, on a glTF metallic-roughness BRDF.
// Needs common/brdf.glsl and atmosphere/functions.glsl included first, and the
// samplers transmittance_lut and irradiance_lut declared.
#ifndef SKYGLASS_ATMOSPHERE_SURFACE_LIGHTING_GLSL
#define SKYGLASS_ATMOSPHERE_SURFACE_LIGHTING_GLSL

// Radiance reflected towards `v` by a surface at `p_km` (planet-centred km), with
// the sun's transmittance to it given (atmosphere_sun_transmittance), for a caller
// that shares that lookup.
vec3 atmosphere_surface_radiance_given(vec3 p_km, vec3 n, vec3 v, vec3 sun, vec3 albedo, float metallic,
                                       float roughness, float occlusion, vec3 sun_transmittance) {
  vec3 sky_irradiance;
  vec3 sun_irradiance =
      atmosphere_sun_and_sky_irradiance_given(irradiance_lut, p_km, n, sun, sun_transmittance, sky_irradiance);
  SurfaceBrdf brdf = make_surface_brdf(albedo, metallic, roughness);
  float ndl = max(dot(n, sun), 0.0);
  // evaluate_brdf already includes n.l, and so does sun_irradiance: divide one out.
  vec3 direct = ndl > 0.0 ? evaluate_brdf(brdf, n, v, sun) * sun_irradiance / ndl : vec3(0.0);
  // Sky light: Lambert on the irradiance, plus the specular share approximated by
  // the same irradiance weighted with Fresnel at normal incidence (no sky probe).
  vec3 reflected = (brdf.diffuse_color + brdf.f0 * (1.0 - brdf.alpha)) * sky_irradiance / PI * occlusion;
  return direct + reflected;
}

// Radiance reflected towards `v` by a surface at `p_km` (planet-centred km).
vec3 atmosphere_surface_radiance(vec3 p_km, vec3 n, vec3 v, vec3 sun, vec3 albedo, float metallic, float roughness,
                                 float occlusion) {
  return atmosphere_surface_radiance_given(p_km, n, v, sun, albedo, metallic, roughness, occlusion,
                                           atmosphere_sun_transmittance(transmittance_lut, p_km, sun));
}

#endif
