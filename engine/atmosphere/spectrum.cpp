#include "engine/atmosphere/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace skyglass::atmosphere {
namespace {

// exp(-(x - mu)^2 / (2 sigma^2)) with sigma1 below the mean, sigma2 above it.
double lobe(double nm, double mu, double sigma1, double sigma2) {
  const double t = (nm - mu) / (nm < mu ? sigma1 : sigma2);
  return std::exp(-0.5 * t * t);
}

// Weight of sample `i` (of wavelengths `w`, any order) in the piecewise-linear
// reconstruction at `nm`, constant beyond the end samples.
double hat(const std::vector<double>& w, size_t i, double nm) {
  std::vector<size_t> order(w.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return w[a] < w[b]; });
  const size_t n = order.size();
  if (nm <= w[order[0]]) return order[0] == i ? 1.0 : 0.0;
  if (nm >= w[order[n - 1]]) return order[n - 1] == i ? 1.0 : 0.0;
  for (size_t k = 0; k + 1 < n; ++k) {
    const double l0 = w[order[k]], l1 = w[order[k + 1]];
    if (nm > l1) continue;
    const double t = (nm - l0) / (l1 - l0);
    if (order[k] == i) return 1.0 - t;
    if (order[k + 1] == i) return t;
    return 0.0;
  }
  return 0.0;
}

// Value at `nm` of a field known at the channel wavelengths. power_law: the power
// law through the two neighbouring samples (both positive), extended beyond the
// ends with the nearest segment's law; otherwise (or with a non-positive sample)
// linear, constant beyond the ends.
double spectral_value(const Rgb& samples, const Rgb& channels, double nm, bool power_law) {
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&](int a, int b) { return channels[a] < channels[b]; });
  const int seg = nm <= channels[order[1]] ? 0 : 1;
  const double l0 = channels[order[seg]], l1 = channels[order[seg + 1]];
  const double v0 = samples[order[seg]], v1 = samples[order[seg + 1]];
  if (power_law && v0 > 0.0 && v1 > 0.0) {
    const double k = std::log(v1 / v0) / std::log(l1 / l0);
    return v0 * std::pow(nm / l0, k);
  }
  if (nm <= l0) return v0;  // only reached below the first sample (segment 0)
  if (nm >= l1) return v1;  // only above the last (segment 1)
  return v0 + (nm - l0) / (l1 - l0) * (v1 - v0);
}

Rgb at(const Rgb& samples, const Rgb& channels, const Rgb& band, bool power_law) {
  return {spectral_value(samples, channels, band[0], power_law), spectral_value(samples, channels, band[1], power_law),
          spectral_value(samples, channels, band[2], power_law)};
}

// XYZ of each hat of `w`: xyz[i][j] = integral of cmf_j * hat_i over 360-830 nm.
std::vector<Rgb> hat_xyz(const std::vector<double>& w) {
  std::vector<Rgb> out(w.size(), Rgb{0, 0, 0});
  for (double nm = 360.0; nm <= 830.0; nm += 1.0)
    for (size_t i = 0; i < w.size(); ++i) {
      const double h = hat(w, i, nm);
      if (h == 0.0) continue;
      for (int j = 0; j < 3; ++j) out[i][size_t(j)] += h * cie_1931(j, nm);
    }
  return out;
}

}  // namespace

double cie_1931(int index, double nm) {
  switch (index) {
    case 0:
      return 1.056 * lobe(nm, 599.8, 37.9, 31.0) + 0.362 * lobe(nm, 442.0, 16.0, 26.7) -
             0.065 * lobe(nm, 501.1, 20.4, 26.2);
    case 1:
      return 0.821 * lobe(nm, 568.8, 46.9, 40.5) + 0.286 * lobe(nm, 530.9, 16.3, 31.1);
    default:
      return 1.217 * lobe(nm, 437.0, 11.8, 36.0) + 0.681 * lobe(nm, 459.0, 26.0, 13.8);
  }
}

std::vector<double> sampled_wavelengths(uint32_t n, const Rgb& channels_nm) {
  if (n == 3) return {channels_nm[0], channels_nm[1], channels_nm[2]};
  if (n < 6 || n % 3 != 0)
    throw std::invalid_argument("wavelengths = " + std::to_string(n) + ": must be 3 or a multiple of 3 from 6 on");
  std::vector<double> w(n);
  for (uint32_t i = 0; i < n; ++i) w[i] = 400.0 + 300.0 * double(i) / double(n - 1);
  return w;
}

AtmosphereParameters parameters_at(const AtmosphereParameters& p, const Rgb& band_nm, const Rgb& channels_nm) {
  AtmosphereParameters q = p;
  q.rayleigh_scattering = at(p.rayleigh_scattering, channels_nm, band_nm, true);
  q.mie_scattering = at(p.mie_scattering, channels_nm, band_nm, true);
  q.mie_extinction = at(p.mie_extinction, channels_nm, band_nm, true);
  // Scattering never exceeds extinction, whatever the two laws do between samples.
  for (size_t c = 0; c < 3; ++c) q.mie_scattering[c] = std::min(q.mie_scattering[c], q.mie_extinction[c]);
  q.absorption_extinction = at(p.absorption_extinction, channels_nm, band_nm, true);
  q.ground_albedo = at(p.ground_albedo, channels_nm, band_nm, false);
  q.solar_irradiance = at(p.solar_irradiance, channels_nm, band_nm, false);
  return q;
}

std::vector<Rgb> channel_projection(const std::vector<double>& wavelengths_nm, const Rgb& channels_nm) {
  // Channel values x with A x = B L, A the XYZ of the channel hats (3 x 3), B the
  // XYZ of the sample hats (3 x N): x = A^-1 B L.
  const std::vector<Rgb> a = hat_xyz({channels_nm[0], channels_nm[1], channels_nm[2]});
  const std::vector<Rgb> b = hat_xyz(wavelengths_nm);
  // m[j][c] = A[j][c] = xyz_j of channel hat c.
  double m[3][3];
  for (int j = 0; j < 3; ++j)
    for (int c = 0; c < 3; ++c) m[j][c] = a[size_t(c)][size_t(j)];
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  if (std::abs(det) < 1e-12) throw std::invalid_argument("channel wavelengths give a singular colour projection");
  double inv[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
      inv[r][c] = (m[r1][c1] * m[r2][c2] - m[r1][c2] * m[r2][c1]) / det;
    }
  std::vector<Rgb> out(wavelengths_nm.size(), Rgb{0, 0, 0});
  for (size_t i = 0; i < wavelengths_nm.size(); ++i)
    for (int c = 0; c < 3; ++c)
      for (int j = 0; j < 3; ++j) out[i][size_t(c)] += inv[c][j] * b[i][size_t(j)];
  return out;
}

}  // namespace skyglass::atmosphere
