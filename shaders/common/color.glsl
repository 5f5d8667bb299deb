// Colour helpers shared by the output passes.
#ifndef SKYGLASS_COLOR_GLSL
#define SKYGLASS_COLOR_GLSL

// IEC 61966-2-1 sRGB encoding of a linear value in [0, 1].
vec3 linear_to_srgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}

// Narkowicz's fit of the ACES filmic curve (2015): the documented tonemap of
// every PNG Skyglass writes. Input is exposed linear radiance.
vec3 tonemap_aces_fitted(vec3 x) {
  const float a = 2.51, b = 0.03, c = 2.43, d = 0.59, e = 0.14;
  return clamp((x * (a * x + b)) / (x * (c * x + d) + e), 0.0, 1.0);
}

#endif
