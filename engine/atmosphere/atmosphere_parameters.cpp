#include "engine/atmosphere/atmosphere_parameters.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace skyglass::atmosphere {
namespace {

// Koschmieder's constant for a 2 % contrast threshold: V = ln(50) / beta_ext.
constexpr double k_koschmieder = 3.912;

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

class Problems {
 public:
  void check(bool ok, const std::string& field, double value, const char* must) {
    if (!ok) list_.push_back(field + " = " + fmt(value) + ": must be " + must);
  }
  void check_rgb(const Rgb& v, const std::string& field, bool allow_zero, const char* must) {
    for (int c = 0; c < 3; ++c) {
      const bool ok = std::isfinite(v[c]) && (allow_zero ? v[c] >= 0.0 : v[c] > 0.0);
      check(ok, field + "[" + std::to_string(c) + "]", v[c], must);
    }
  }
  void throw_if_any() const {
    if (list_.empty()) return;
    std::string text = "invalid atmosphere parameters:";
    for (const std::string& p : list_) text += "\n  " + p;
    throw std::invalid_argument(text);
  }

 private:
  std::vector<std::string> list_;
};

}  // namespace

AtmosphereParameters earth() { return AtmosphereParameters{}; }

double resolved_mu_s_min(const AtmosphereParameters& p, bool fp32_tables) {
  if (p.mu_s_min) return *p.mu_s_min;
  const double degrees = fp32_tables ? 120.0 : 102.0;
  return std::cos(degrees * std::numbers::pi / 180.0);
}

void validate(const AtmosphereParameters& p) {
  Problems e;
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  const auto non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
  e.check(positive(p.bottom_radius_m), "bottom_radius_m", p.bottom_radius_m, "a positive number of metres");
  e.check(positive(p.top_radius_m) && p.top_radius_m > p.bottom_radius_m, "top_radius_m", p.top_radius_m,
          "greater than bottom_radius_m");
  e.check_rgb(p.rayleigh_scattering, "rayleigh_scattering", true, "finite and >= 0 (m^-1)");
  e.check(positive(p.rayleigh_scale_height_m), "rayleigh_scale_height_m", p.rayleigh_scale_height_m, "> 0 m");
  e.check_rgb(p.mie_scattering, "mie_scattering", true, "finite and >= 0 (m^-1)");
  e.check_rgb(p.mie_extinction, "mie_extinction", true, "finite and >= 0 (m^-1)");
  for (int c = 0; c < 3; ++c)
    e.check(!(p.mie_scattering[c] > p.mie_extinction[c]), "mie_scattering[" + std::to_string(c) + "]",
            p.mie_scattering[c], "<= mie_extinction (scattering is part of extinction)");
  e.check(positive(p.mie_scale_height_m), "mie_scale_height_m", p.mie_scale_height_m, "> 0 m");
  e.check(std::isfinite(p.mie_g) && std::abs(p.mie_g) < 1.0, "mie_g", p.mie_g, "in (-1, 1)");
  e.check_rgb(p.absorption_extinction, "absorption_extinction", true, "finite and >= 0 (m^-1)");
  e.check(non_negative(p.absorption_bottom_m), "absorption_bottom_m", p.absorption_bottom_m, ">= 0 m");
  e.check(std::isfinite(p.absorption_peak_m) && p.absorption_peak_m > p.absorption_bottom_m, "absorption_peak_m",
          p.absorption_peak_m, "> absorption_bottom_m");
  e.check(std::isfinite(p.absorption_top_m) && p.absorption_top_m > p.absorption_peak_m, "absorption_top_m",
          p.absorption_top_m, "> absorption_peak_m");
  for (int c = 0; c < 3; ++c)
    e.check(non_negative(p.ground_albedo[c]) && p.ground_albedo[c] <= 1.0, "ground_albedo[" + std::to_string(c) + "]",
            p.ground_albedo[c], "in [0, 1]");
  e.check_rgb(p.solar_irradiance, "solar_irradiance", true, "finite and >= 0 (W m^-2 nm^-1)");
  e.check(positive(p.sun_angular_radius) && p.sun_angular_radius < 0.5, "sun_angular_radius", p.sun_angular_radius,
          "in (0, 0.5) rad");
  if (p.mu_s_min)
    e.check(std::isfinite(*p.mu_s_min) && *p.mu_s_min > -1.0 && *p.mu_s_min < 0.0, "mu_s_min", *p.mu_s_min,
            "in (-1, 0)");
  e.throw_if_any();
}

AtmosphereParameters with_visibility_km(const AtmosphereParameters& p, double km) {
  if (!(std::isfinite(km) && km > 0.0))
    throw std::invalid_argument("visibility_km = " + fmt(km) + ": must be a positive number of kilometres");
  const double total = k_koschmieder / (km * 1000.0);  // m^-1 at 550 nm
  const double mie = total - p.rayleigh_scattering[1];
  if (!(mie > 0.0))
    throw std::invalid_argument("visibility_km = " + fmt(km) + ": longer than the Rayleigh-only visibility of " +
                                fmt(k_koschmieder / p.rayleigh_scattering[1] / 1000.0) + " km");
  AtmosphereParameters out = p;
  for (int c = 0; c < 3; ++c) {
    // Keep the haze's single-scattering albedo and its spectral shape (grey by default).
    const double green = p.mie_extinction[1] > 0.0 ? p.mie_extinction[c] / p.mie_extinction[1] : 1.0;
    const double albedo = p.mie_extinction[c] > 0.0 ? p.mie_scattering[c] / p.mie_extinction[c] : 0.9;
    out.mie_extinction[c] = mie * green;
    out.mie_scattering[c] = mie * green * albedo;
  }
  return out;
}

double visibility_km(const AtmosphereParameters& p) {
  return k_koschmieder / (p.rayleigh_scattering[1] + p.mie_extinction[1]) / 1000.0;
}

}  // namespace skyglass::atmosphere
