#version 460
// Evaluates the render-time functions (functions.glsl) for a list of queries, so
// that `skyglass sky` and the tests see exactly what the renderer computes.
// Mode 0, sky view: in = (altitude m, view zenith deg, sun zenith deg, view-sun azimuth deg);
//   out[5i..] = radiance (rgb, a: luminance cd m^-2), transmittance to the top,
//   sun irradiance and sky irradiance on a horizontal surface, unused.
// Mode 1, table lookups: in = (r km, mu, mu_s, nu);
//   out[5i..] = transmittance to the top (0 for ground rays), scattering table,
//   single-Mie table, irradiance table (r, mu_s), (ground flag, 0, 0, 0).
#extension GL_GOOGLE_include_directive : require
#include "shared/bindings.h"
layout(local_size_x = 64) in;
#include "shared/atmosphere_types.h"
layout(std140, set = 0, binding = ATMOSPHERE_NODE_BINDING_UNIFORMS) uniform AtmosphereBlock { AtmosphereUniforms atmosphere; };
layout(push_constant) uniform Push { AtmosphereQueryConstants pc; };
#include "atmosphere/functions.glsl"
layout(set = 0, binding = ATMOSPHERE_QUERY_BINDING_TRANSMITTANCE) uniform sampler2D transmittance;
layout(set = 0, binding = ATMOSPHERE_QUERY_BINDING_SCATTERING) uniform sampler3D scattering;
layout(set = 0, binding = ATMOSPHERE_QUERY_BINDING_SINGLE_MIE) uniform sampler3D single_mie;
layout(set = 0, binding = ATMOSPHERE_QUERY_BINDING_IRRADIANCE) uniform sampler2D irradiance;
layout(std430, set = 0, binding = ATMOSPHERE_QUERY_BINDING_QUERIES) readonly buffer Queries { vec4 queries[]; };
layout(std430, set = 0, binding = ATMOSPHERE_QUERY_BINDING_RESULTS) writeonly buffer Results { vec4 results[]; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= pc.params.x) return;
  vec4 q = queries[i];
  if (pc.params.y == 1u) {
    float r = q.x, mu = q.y, mu_s = q.z, nu = q.w;
    bool ground = ray_hits_ground(r, mu);
    uvec4 size = atmosphere.scattering_size;
    results[5u * i + 0u] = vec4(ground ? vec3(0.0) : transmittance_to_top(transmittance, r, mu), 0.0);
    results[5u * i + 1u] = vec4(ray_scattering_lookup(scattering, size, r, mu, mu_s, nu, ground), 0.0);
    results[5u * i + 2u] = vec4(mie_ray_scattering_lookup(single_mie, size, r, mu, mu_s, nu, ground), 0.0);
    results[5u * i + 3u] = vec4(irradiance_lookup(irradiance, r, mu_s), 0.0);
    results[5u * i + 4u] = vec4(ground ? 1.0 : 0.0, 0.0, 0.0, 0.0);
    return;
  }
  const float deg = k_pi / 180.0;
  // Altitudes in double-free float km: 1 mm rounds to the ground, which is what the tables resolve anyway.
  vec3 camera = vec3(0.0, 0.0, ATMO_BOTTOM + max(q.x, 0.0) / 1000.0);
  float sz = q.z * deg, az = q.w * deg;
  // From the elevation, not the zenith angle: cos(90 deg) in float is -4.4e-8,
  // which made the horizontal ray from 0 m a ray into the ground (0 radiance)
  // while its neighbour at 89.99 deg sees the bright horizon; sin(0) is 0.
  float ve = (90.0 - q.y) * deg;
  vec3 view = vec3(cos(ve) * cos(az), cos(ve) * sin(az), sin(ve));
  vec3 sun = vec3(sin(sz), 0.0, cos(sz));
  vec3 t;
  vec3 radiance = atmosphere_sky_radiance(transmittance, scattering, single_mie, camera, normalize(view), sun, t);
  vec3 sky;
  vec3 sun_e = atmosphere_sun_and_sky_irradiance(transmittance, irradiance, camera, vec3(0.0, 0.0, 1.0), sun, sky);
  results[5u * i + 0u] = vec4(radiance, dot(radiance, atmosphere.radiance_to_luminance.rgb));
  results[5u * i + 1u] = vec4(t, 0.0);
  results[5u * i + 2u] = vec4(sun_e, 0.0);
  results[5u * i + 3u] = vec4(sky, 0.0);
  results[5u * i + 4u] = vec4(0.0);
}
