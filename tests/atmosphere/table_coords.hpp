#pragma once
// The tables' documented parameterization (shaders/atmosphere/parameterization.glsl)
// restated in double precision for the tests: which (r, mu, ...) a texel centre holds.
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace skyglass::test {

struct TableGeometry {
  double bottom, top, mu_s_min;
  double H() const { return std::sqrt(top * top - bottom * bottom); }
  double distance_to_top(double r, double mu) const {
    return std::max(-r * mu + std::sqrt(std::max(r * r * (mu * mu - 1) + top * top, 0.0)), 0.0);
  }

  /// The ray-integrated scattering tables store each ray divided by a function
  /// of its length d (ray_length_scale in shaders/atmosphere/lookups.glsl):
  /// d / (1 + d / 1 km) for ground rays, d / 100 km for sky rays (d to the top).
  /// Multiply a texel by this to get radiance.
  double ray_length_scale(double r, double mu, bool ground) const {
    if (ground) {
      const double disc = r * r * (mu * mu - 1) + bottom * bottom;
      const double d = std::max(-r * mu - std::sqrt(std::max(disc, 0.0)), 0.0);
      return d / (1.0 + d / 1.0);
    }
    return distance_to_top(r, mu) / 100.0;
  }

  /// The single-Mie table's sky rows are further divided by the Mie density at the
  /// ray's lowest point (mie_log_offset in lookups.glsl); multiply a single-Mie texel
  /// by this as well. mie_scale_height in km.
  double mie_density_factor(double r, double mu, bool ground, double mie_scale_height) const {
    if (ground) return 1.0;
    const double h = mu >= 0 ? r - bottom : r * std::sqrt(std::max(1 - mu * mu, 0.0)) - bottom;
    return std::exp(-std::max(h, 0.0) / mie_scale_height);
  }

  void transmittance_texel(uint32_t x, uint32_t y, uint32_t w, uint32_t h, double& r, double& mu) const {
    const double x_mu = double(x) / (w - 1), x_r = double(y) / (h - 1);
    const double rho = H() * x_r;
    r = std::sqrt(rho * rho + bottom * bottom);
    const double d_min = top - r, d_max = rho + H(), d = d_min + x_mu * (d_max - d_min);
    mu = d == 0 ? 1.0 : std::clamp((H() * H() - rho * rho - d * d) / (2 * r * d), -1.0, 1.0);
  }

  void scattering_texel(uint32_t x, uint32_t y, uint32_t z, uint32_t nr, uint32_t nmu, uint32_t nmus, uint32_t nnu,
                        double& r, double& mu, double& mu_s, double& nu, bool& ground) const {
    const uint32_t nu_i = x / nmus, mu_s_i = x % nmus;
    const double rho = H() * double(z) / (nr - 1);
    r = std::sqrt(rho * rho + bottom * bottom);
    const uint32_t half = nmu / 2;
    ground = y < half;
    if (ground) {
      const double xx = double(half - 1 - y) / (half - 1);
      const double d_min = r - bottom, d_max = rho, d = d_min + (d_max - d_min) * xx;
      mu = d == 0 ? -1.0 : std::clamp(-(rho * rho + d * d) / (2 * r * d), -1.0, 1.0);
    } else {
      const double xx = double(y - half) / (half - 1);
      const double d_min = top - r, d_max = rho + H(), d = d_min + (d_max - d_min) * xx;
      mu = d == 0 ? 1.0 : std::clamp((H() * H() - rho * rho - d * d) / (2 * r * d), -1.0, 1.0);
    }
    const double x_mu_s = double(mu_s_i) / (nmus - 1);
    const double d_min = top - bottom, d_max = H();
    const double A = (distance_to_top(bottom, mu_s_min) - d_min) / (d_max - d_min);
    const double a = (A - x_mu_s * A) / (1 + x_mu_s * A);
    const double d = d_min + std::min(a, A) * (d_max - d_min);
    mu_s = d == 0 ? 1.0 : std::clamp((H() * H() - d * d) / (2 * bottom * d), -1.0, 1.0);
    nu = -1.0 + 2.0 * nu_i / (nnu - 1);
    const double spread = std::sqrt(std::max((1 - mu * mu) * (1 - mu_s * mu_s), 0.0));
    nu = std::clamp(nu, mu * mu_s - spread, mu * mu_s + spread);
  }
};

}  // namespace skyglass::test
