// glTF metallic-roughness BRDF (glTF 2.0 spec, appendix B): Lambert diffuse plus
// GGX / Smith-correlated visibility / Schlick Fresnel specular.
#ifndef SKYGLASS_BRDF_GLSL
#define SKYGLASS_BRDF_GLSL

const float PI = 3.14159265358979;

struct SurfaceBrdf {
  vec3 diffuse_color;  // albedo / pi is applied in the evaluation
  vec3 f0;
  float alpha;         // roughness^2
};

SurfaceBrdf make_surface_brdf(vec3 base_color, float metallic, float roughness) {
  SurfaceBrdf s;
  s.diffuse_color = base_color * (1.0 - metallic);
  s.f0 = mix(vec3(0.04), base_color, metallic);
  float r = clamp(roughness, 0.03, 1.0);  // a perfect mirror makes the sun a single-pixel spike
  s.alpha = r * r;
  return s;
}

// Reflected radiance per unit irradiance from direction l (already times n.l).
vec3 evaluate_brdf(SurfaceBrdf s, vec3 n, vec3 v, vec3 l) {
  float ndl = max(dot(n, l), 0.0);
  if (ndl <= 0.0) return vec3(0.0);
  float ndv = max(dot(n, v), 1e-4);
  vec3 h = normalize(l + v);
  float ndh = max(dot(n, h), 0.0);
  float vdh = max(dot(v, h), 0.0);
  float a2 = s.alpha * s.alpha;
  float d = a2 / (PI * pow(ndh * ndh * (a2 - 1.0) + 1.0, 2.0));
  float vis = 0.5 / (ndl * sqrt(ndv * ndv * (1.0 - a2) + a2) + ndv * sqrt(ndl * ndl * (1.0 - a2) + a2));
  vec3 f = s.f0 + (1.0 - s.f0) * pow(1.0 - vdh, 5.0);
  vec3 diffuse = (1.0 - f) * s.diffuse_color / PI;
  return (diffuse + f * d * vis) * ndl;
}

#endif
