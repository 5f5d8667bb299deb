#include "engine/atmosphere/lut_settings.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace skyglass::atmosphere {

LutSettings LutSettings::fast() {
  // Chosen against a converged integration of the sky luminance, in clear air and
  // in 30 km haze, sun up and at twilight (the errors, the cost and the rejected
  // alternatives are in docs/atmosphere-luts.md): halving the density grid's r as
  // well, or fewer density directions, cost several times the error at twilight
  // and in haze, so the density grid halves mu only and the directions stay 16.
  LutSettings s;
  s.density = {32, 64, 32, 8};
  s.single_segments = 50;
  s.multiple_segments = 20;
  return s;
}

ScatteringSize resolved_density_size(const LutSettings& s) {
  ScatteringSize d = s.density;
  if (d.r == 0) d.r = s.scattering.r;
  if (d.mu == 0) d.mu = s.scattering.mu;
  if (d.mu_s == 0) d.mu_s = s.scattering.mu_s;
  if (d.nu == 0) d.nu = s.scattering.nu;
  return d;
}

void validate(const LutSettings& s) {
  std::vector<std::string> e;
  const auto at_least = [&](uint32_t v, uint32_t min, const char* name) {
    if (v < min) e.push_back(std::string(name) + " = " + std::to_string(v) + ": must be >= " + std::to_string(min));
  };
  const auto size4 = [&](const ScatteringSize& z, const std::string& name) {
    at_least(z.r, 2, (name + ".r").c_str());
    at_least(z.mu, 4, (name + ".mu").c_str());
    if (z.mu % 2 != 0) e.push_back(name + ".mu = " + std::to_string(z.mu) + ": must be even (two ray families)");
    at_least(z.mu_s, 2, (name + ".mu_s").c_str());
    at_least(z.nu, 2, (name + ".nu").c_str());
    if (uint64_t(z.nu) * z.mu_s > 16384)
      e.push_back(name + ".nu * mu_s = " + std::to_string(z.nu * z.mu_s) + ": must be <= 16384 (3D texture width)");
    if (z.mu > 16384 || z.r > 2048) e.push_back(name + ": mu must be <= 16384 and r <= 2048");
  };
  at_least(s.transmittance_width, 2, "transmittance_width");
  at_least(s.transmittance_height, 2, "transmittance_height");
  at_least(s.irradiance_width, 2, "irradiance_width");
  at_least(s.irradiance_height, 2, "irradiance_height");
  size4(s.scattering, "scattering");
  size4(resolved_density_size(s), "density");
  at_least(s.density_directions, 2, "density_directions");
  at_least(s.single_segments, 4, "single_segments");
  at_least(s.multiple_segments, 2, "multiple_segments");
  if (s.single_segments > 1000 || s.multiple_segments > 1000)
    e.push_back("single_segments / multiple_segments: must be <= 1000 (cost grows linearly)");
  if (s.density_directions > 16)
    e.push_back("density_directions = " + std::to_string(s.density_directions) +
                ": must be <= 16 (the directions live in 32 KiB of shared memory)");
  if (!s.adaptive) at_least(s.orders, 1, "orders");
  if (s.orders > 64) e.push_back("orders = " + std::to_string(s.orders) + ": must be <= 64");
  if (s.adaptive && !(std::isfinite(s.epsilon) && s.epsilon > 0.0))
    e.push_back("epsilon = " + std::to_string(s.epsilon) + ": must be > 0");
  if (s.adaptive) at_least(s.max_orders, 2, "max_orders");
  if (s.wavelengths != 3 && (s.wavelengths < 6 || s.wavelengths > 30 || s.wavelengths % 3 != 0))
    e.push_back("wavelengths = " + std::to_string(s.wavelengths) +
                ": must be 3 (the channels, 680, 550, 440 nm) or a multiple of 3 from 6 to 30 (bands of three "
                "wavelengths over 400-700 nm, projected onto the channels)");
  if (s.adaptive && s.wavelengths != 3)
    e.push_back("adaptive orders with wavelengths = " + std::to_string(s.wavelengths) +
                ": adaptive orders need 3 wavelengths (use a fixed number of orders)");
  if (e.empty()) return;
  std::string text = "invalid atmosphere LUT settings:";
  for (const std::string& p : e) text += "\n  " + p;
  throw std::invalid_argument(text);
}

namespace {
uint64_t texels(const ScatteringSize& z) { return uint64_t(z.r) * z.mu * z.mu_s * z.nu; }
}  // namespace

uint64_t output_bytes(const LutSettings& s) {
  const uint64_t scattering_texel = s.fp32_scattering ? 16 : 8;
  return uint64_t(s.transmittance_width) * s.transmittance_height * 16 +
         uint64_t(s.irradiance_width) * s.irradiance_height * 16 + 2 * texels(s.scattering) * scattering_texel;
}

uint64_t intermediate_bytes(const LutSettings& s) {
  // Direct and delta irradiance (fp32); single Rayleigh (table precision); the
  // multiple-scattering delta (fp32) and the density at its own size (fp32).
  const uint64_t scattering_texel = s.fp32_scattering ? 16 : 8;
  const uint64_t one_band = 2 * uint64_t(s.irradiance_width) * s.irradiance_height * 16 +
                            texels(s.scattering) * scattering_texel + texels(s.scattering) * 16 +
                            texels(resolved_density_size(s)) * 16;
  if (s.wavelengths == 3) return one_band;
  // More wavelengths: every band keeps its own tables, outputs included (the
  // outputs proper are the projected sums).
  return uint64_t(s.wavelengths / 3) * (one_band + output_bytes(s));
}

std::string describe(const LutSettings& s) {
  const ScatteringSize d = resolved_density_size(s);
  std::ostringstream o;
  o << "scattering " << s.scattering.r << "x" << s.scattering.mu << "x" << s.scattering.mu_s << "x" << s.scattering.nu
    << (s.fp32_scattering ? " fp32" : " fp16") << ", density " << d.r << "x" << d.mu << "x" << d.mu_s << "x" << d.nu
    << " with " << s.density_directions << "x" << 2 * s.density_directions << " directions, "
    << s.single_segments << "/" << s.multiple_segments << " segments (single/multiple), ";
  if (s.adaptive)
    o << "adaptive orders (eps " << s.epsilon << ", max " << s.max_orders << ")";
  else
    o << s.orders << " order(s)";
  if (s.wavelengths != 3) o << ", " << s.wavelengths << " wavelengths";
  return o.str();
}

}  // namespace skyglass::atmosphere
