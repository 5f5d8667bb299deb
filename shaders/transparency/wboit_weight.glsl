// The WBOIT depth weight (McGuire & Bavoil 2013 eq. 6 form: w = alpha * d(z)).
// The paper's d(z) curves are tuned for 0.1..500 view units and flatten beyond
// ~200 m, where a street scene still has windows and cars. Skyglass uses a
// pure power law of the distance, d(z) = (z / 10 m)^-4, which is scale
// invariant: two layers 10 % apart in distance get the same weight ratio
// (1.1^4 = 1.46) at 1 m, 100 m or 5 km. It spans 1e12 (0.01 m) .. 1e-12 (10 km),
// far beyond fp16, so accumulation is fp32 (RGBA32F + R32F, blendable on
// lavapipe and every desktop GPU); no pre-exposure is needed.
#ifndef SKYGLASS_WBOIT_WEIGHT_GLSL
#define SKYGLASS_WBOIT_WEIGHT_GLSL

float wboit_weight(float distance_m, float alpha) {
  float z = clamp(distance_m, 1e-2, 1e5) / 10.0;
  float z2 = z * z;
  return alpha * clamp(1.0 / (z2 * z2), 1e-20, 1e20);
}

#endif
