#version 460
// Transmittance to the top of the atmosphere, T(r, mu) = exp(-depth), for sky
// rays, stored as the optical depth of the three extinction profiles integrated over 500 segments.
// The exponential profiles use the log-linear segment rule (exact along vertical
// rays), ozone's piecewise-linear tent the trapezoid rule.
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
layout(local_size_x = 8, local_size_y = 8) in;
#include "atmosphere/atmosphere_common.glsl"
layout(set = 0, binding = ATMOSPHERE_TRANSMITTANCE_BINDING_OUT, rgba32f) uniform writeonly image2D out_transmittance;

const int k_segments = 500;

void main() {
  uvec2 size = atmosphere.table_sizes.xy;
  uvec2 texel = gl_GlobalInvocationID.xy;
  if (texel.x >= size.x || texel.y >= size.y) return;
  float r, mu;
  transmittance_r_mu((vec2(texel) + 0.5) / vec2(size), r, mu);
  float step = distance_to_top(r, mu) / float(k_segments);
  float inv_hr = atmosphere.rayleigh_scattering.w, inv_hm = atmosphere.mie_scattering.w;
  float h0 = r - ATMO_BOTTOM;
  float rayleigh = 0.0, mie = 0.0, ozone = 0.0;
  float prev_o = ozone_density(h0);
  for (int i = 1; i <= k_segments; ++i) {
    float h1 = altitude_after(r, mu, float(i) * step);
    rayleigh += log_linear_segment(exp(-h0 * inv_hr), exp(-h1 * inv_hr), -h0 * inv_hr, -h1 * inv_hr, step);
    mie += log_linear_segment(exp(-h0 * inv_hm), exp(-h1 * inv_hm), -h0 * inv_hm, -h1 * inv_hm, step);
    float o = ozone_density(h1);
    ozone += 0.5 * step * (prev_o + o);
    prev_o = o;
    h0 = h1;
  }
  vec3 depth = atmosphere.rayleigh_scattering.rgb * rayleigh + atmosphere.mie_extinction.rgb * mie +
               atmosphere.absorption_extinction.rgb * ozone;
  // Stored as optical depth: it is close to linear between texels, where exp(-depth)
  // is convex and linear filtering overestimates grazing sunlight by up to 15 %.
  imageStore(out_transmittance, ivec2(texel), vec4(depth, 1.0));
}
