// Body of atmosphere_multiple_scattering_fp16/_fp32.comp: the includer defines TABLE_FORMAT
// (rgba16f or rgba32f), since storage images need their format in the shader
// (lavapipe lacks shaderStorageImage{Read,Write}WithoutFormat).
// Multiple scattering of order k: the density J_k integrated along each ray
// (trapezoid rule over LutSettings::multiple_segments segments, default 50, attenuated by the transmittance from the
// ray's origin). Writes the order's delta (with phase, the input of order k+1)
// and adds delta / rayleigh_phase(nu) to the scattering table; order 2 starts
// the table from single Rayleigh, so that a skipped single-scattering node never
// leaves a stale sum behind.
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
#include "atmosphere/atmosphere_common.glsl"
layout(set = 0, binding = 1) uniform sampler2D transmittance;
layout(set = 0, binding = 2) uniform sampler3D density;
layout(set = 0, binding = 3, rgba32f) uniform writeonly image3D out_delta;
layout(set = 0, binding = 4, TABLE_FORMAT) uniform image3D scattering;       // read-write accumulation
layout(set = 0, binding = 5, TABLE_FORMAT) uniform readonly image3D single_rayleigh;  // order 2 only


void main() {
  uvec4 size = pc.target_size;
  int segments = int(pc.params.w);
  uvec3 texel;
  if (!texel_in_table(size, texel)) return;
  float r, mu, mu_s, nu;
  bool ground;
  scattering_parameters(size, texel, r, mu, mu_s, nu, ground);
  float step = distance_to_nearest_boundary(r, mu, ground) / float(segments);
  vec3 sum = vec3(0.0);
  for (int i = 0; i <= segments; ++i) {
    float d = float(i) * step;
    float r_d = clamp_radius(radius_after(r, mu, d));
    float mu_d = clamp_cosine((r * mu + d) / r_d);
    float mu_s_d = clamp_cosine((r * mu_s + d * nu) / r_d);
    vec3 j = scattering_lookup(density, pc.source_size, r_d, mu_d, mu_s_d, nu, ground);
    float w = (i == 0 || i == segments) ? 0.5 : 1.0;
    sum += w * j * transmittance_segment(transmittance, r, mu, d, ground);
  }
  // Ground rays are stored divided by ground_ray_scale (lookups.glsl): sum * step /
  // (d / (1 + d / 1 km)) = sum / segments * (1 + d / 1 km), defined even for d = 0.
  float length_to_boundary = step * float(segments);
  vec3 delta = ground ? sum / float(segments) * (1.0 + length_to_boundary / k_ground_scale_km) : sum * step;
  imageStore(out_delta, ivec3(texel), vec4(delta, 1.0));
  vec3 base = pc.params.z == 1u ? imageLoad(single_rayleigh, ivec3(texel)).rgb : imageLoad(scattering, ivec3(texel)).rgb;
  imageStore(scattering, ivec3(texel), vec4(base + delta / rayleigh_phase(nu), 1.0));
}
