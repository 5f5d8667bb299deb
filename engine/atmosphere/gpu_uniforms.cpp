#include "engine/atmosphere/gpu_uniforms.hpp"

#include <cmath>

namespace skyglass::atmosphere {
namespace {

double photopic(double nm) {
  const double t1 = (nm - 568.8) * (nm < 568.8 ? 0.0213 : 0.0247);
  const double t2 = (nm - 530.9) * (nm < 530.9 ? 0.0613 : 0.0322);
  return 0.821 * std::exp(-0.5 * t1 * t1) + 0.286 * std::exp(-0.5 * t2 * t2);
}

// Weight of sample `c` in the piecewise-linear reconstruction at `nm` (samples
// are sorted by wavelength inside; constant extension beyond the ends).
double hat(const Rgb& w, int c, double nm) {
  int order[3] = {0, 1, 2};
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (w[order[j]] < w[order[i]]) std::swap(order[i], order[j]);
  const double l0 = w[order[0]], l1 = w[order[1]], l2 = w[order[2]];
  double weights[3] = {0, 0, 0};
  if (nm <= l0) {
    weights[0] = 1;
  } else if (nm >= l2) {
    weights[2] = 1;
  } else if (nm <= l1) {
    const double t = (nm - l0) / (l1 - l0);
    weights[0] = 1 - t;
    weights[1] = t;
  } else {
    const double t = (nm - l1) / (l2 - l1);
    weights[1] = 1 - t;
    weights[2] = t;
  }
  for (int i = 0; i < 3; ++i)
    if (order[i] == c) return weights[i];
  return 0;
}

glm::vec4 rgb(const Rgb& v, double scale, double w) {
  return {float(v[0] * scale), float(v[1] * scale), float(v[2] * scale), float(w)};
}

}  // namespace

Rgb radiance_to_luminance(const Rgb& wavelengths_nm) {
  Rgb out{0, 0, 0};
  for (double nm = 360.0; nm <= 830.0; nm += 1.0)
    for (int c = 0; c < 3; ++c) out[c] += 683.0 * photopic(nm) * hat(wavelengths_nm, c, nm);
  return out;
}

gpu::AtmosphereUniforms make_uniforms(const AtmosphereParameters& p, const LutSettings& s) {
  validate(p);
  validate(s);
  constexpr double km = 1000.0;  // m -> km, and m^-1 -> km^-1
  const double bottom = p.bottom_radius_m / km, top = p.top_radius_m / km;
  gpu::AtmosphereUniforms u{};
  u.solar_irradiance = rgb(p.solar_irradiance, 1.0, p.sun_angular_radius);
  u.rayleigh_scattering = rgb(p.rayleigh_scattering, km, km / p.rayleigh_scale_height_m);
  u.mie_scattering = rgb(p.mie_scattering, km, km / p.mie_scale_height_m);
  u.mie_extinction = rgb(p.mie_extinction, km, p.mie_g);
  u.absorption_extinction = rgb(p.absorption_extinction, km, 0.0);
  u.absorption_profile = {float(p.absorption_bottom_m / km), float(p.absorption_peak_m / km),
                          float(p.absorption_top_m / km), 0.0f};
  u.ground_albedo = rgb(p.ground_albedo, 1.0, 0.0);
  u.radii = {float(bottom), float(top), float(resolved_mu_s_min(p, s.fp32_scattering)),
             float(std::sqrt(top * top - bottom * bottom))};
  u.scattering_size = {s.scattering.r, s.scattering.mu, s.scattering.mu_s, s.scattering.nu};
  u.table_sizes = {s.transmittance_width, s.transmittance_height, s.irradiance_width, s.irradiance_height};
  u.radiance_to_luminance = rgb(radiance_to_luminance(), 1.0, 0.0);
  return u;
}

}  // namespace skyglass::atmosphere
