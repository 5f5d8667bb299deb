// The sky-view LUT's parameterization (Hillaire 2020, section 5.3), shared by the
// compute pass that fills it and the lighting that reads it. A texel is a view
// direction seen from the camera: x is the azimuth from the sun's vertical plane
// (the sky is mirror-symmetric about it), u = sin(azimuth / 2), which packs texels
// toward the sun; y holds two halves, one per ray family (as the Bruneton mu axis),
// so filtering never mixes sky rays with ground rays. Sky half (v < 0.5): zenith
// angle theta in [0, theta_h], coord = 1 - sqrt(1 - theta / theta_h), dense at the
// horizon; ground half: theta in [theta_h, pi], coord = sqrt((theta - theta_h) / beta),
// dense just below it. theta_h = pi - beta, beta = asin(R_b / r) the planet's
// angular radius. Texel centres sit on coord = 0 and 1 (tc()), so nothing is extrapolated.
// Needs atmosphere/parameterization.glsl (through functions.glsl or lookups.glsl).
#ifndef SKYGLASS_ATMOSPHERE_SKY_VIEW_GLSL
#define SKYGLASS_ATMOSPHERE_SKY_VIEW_GLSL

// Camera-local frame: up from the planet centre, forward toward the sun's azimuth.
struct SkyViewFrame {
  vec3 up, forward, side;
  float r;        // camera radius, km
  float theta_h;  // zenith angle of the ground horizon
};

SkyViewFrame sky_view_frame(vec3 camera_km, vec3 sun) {
  SkyViewFrame f;
  f.r = clamp_radius(length(camera_km));
  f.up = camera_km / max(length(camera_km), 1e-6);
  vec3 h = sun - f.up * dot(sun, f.up);
  // A sun at the zenith (or nadir) has no azimuth: any horizontal axis serves.
  if (dot(h, h) < 1e-12) h = abs(f.up.x) < 0.9 ? cross(f.up, vec3(1, 0, 0)) : cross(f.up, vec3(0, 0, 1));
  f.forward = normalize(h);
  f.side = cross(f.up, f.forward);
  float beta = asin(clamp(ATMO_BOTTOM / f.r, 0.0, 1.0));
  f.theta_h = k_pi - beta;
  return f;
}

float sky_view_tc(float x, float n) { return 0.5 / n + x * (1.0 - 1.0 / n); }

// Texture coordinates of `view_ray`; `ground` is the ray family (decided once per ray).
vec2 sky_view_uv(SkyViewFrame f, vec3 view_ray, bool ground, vec2 size) {
  float cos_theta = clamp(dot(view_ray, f.up), -1.0, 1.0);
  float theta = acos(cos_theta);
  vec2 horizontal = vec2(dot(view_ray, f.forward), dot(view_ray, f.side));
  float hl = length(horizontal);
  float cos_az = hl > 1e-6 ? clamp(horizontal.x / hl, -1.0, 1.0) : 1.0;
  float u = sqrt(max(0.5 - 0.5 * cos_az, 0.0));
  float half_h = size.y * 0.5;
  float v;
  if (!ground) {
    float x = clamp(theta / f.theta_h, 0.0, 1.0);
    v = 0.5 * sky_view_tc(1.0 - sqrt(1.0 - x), half_h);
  } else {
    float x = clamp((theta - f.theta_h) / (k_pi - f.theta_h), 0.0, 1.0);
    v = 0.5 + 0.5 * sky_view_tc(sqrt(x), half_h);
  }
  return vec2(sky_view_tc(u, size.x), v);
}

// The direction and family of texel `texel` of a LUT of `size` texels (size.y even).
vec3 sky_view_direction(SkyViewFrame f, uvec2 texel, uvec2 size, out bool ground) {
  uint half_h = size.y / 2u;
  float u = float(texel.x) / float(max(size.x - 1u, 1u));
  ground = texel.y >= half_h;
  float coord = float(texel.y - (ground ? half_h : 0u)) / float(max(half_h - 1u, 1u));
  float theta;
  if (!ground) {
    float s = 1.0 - coord;
    theta = (1.0 - s * s) * f.theta_h;
  } else {
    theta = f.theta_h + coord * coord * (k_pi - f.theta_h);
  }
  float cos_az = 1.0 - 2.0 * u * u;
  float sin_az = safe_sqrt(1.0 - cos_az * cos_az);
  float sin_theta = sin(theta);
  return normalize(f.up * cos(theta) + sin_theta * (f.forward * cos_az + f.side * sin_az));
}

#endif
