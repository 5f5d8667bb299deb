// More than three wavelengths, CPU side (engine/atmosphere/spectrum.hpp): the
// sampled wavelengths, the parameters at a band, and the colour-preserving
// projection onto the three channels. The XYZ integrals here are written
// independently of spectrum.cpp: trapezoids over 0.05 nm of each spectrum's
// piecewise-linear reconstruction.
#include "engine/atmosphere/gpu_uniforms.hpp"
#include "engine/atmosphere/spectrum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace skyglass::atmosphere {
namespace {

// Piecewise-linear through (w[i], v[i]), constant beyond the ends.
double reconstruct(std::vector<double> w, std::vector<double> v, double nm) {
  std::vector<size_t> k(w.size());
  for (size_t i = 0; i < k.size(); ++i) k[i] = i;
  std::sort(k.begin(), k.end(), [&](size_t a, size_t b) { return w[a] < w[b]; });
  if (nm <= w[k.front()]) return v[k.front()];
  if (nm >= w[k.back()]) return v[k.back()];
  for (size_t i = 0; i + 1 < k.size(); ++i)
    if (nm <= w[k[i + 1]]) {
      const double t = (nm - w[k[i]]) / (w[k[i + 1]] - w[k[i]]);
      return v[k[i]] + t * (v[k[i + 1]] - v[k[i]]);
    }
  return v[k.back()];
}

Rgb xyz(const std::vector<double>& w, const std::vector<double>& v) {
  Rgb out{0, 0, 0};
  const double h = 0.05;
  for (double nm = 360.0; nm < 830.0; nm += h)
    for (int j = 0; j < 3; ++j)
      out[size_t(j)] += 0.5 * h * (cie_1931(j, nm) * reconstruct(w, v, nm) + cie_1931(j, nm + h) * reconstruct(w, v, nm + h));
  return out;
}

std::vector<double> channels() { return {k_default_wavelengths_nm[0], k_default_wavelengths_nm[1], k_default_wavelengths_nm[2]}; }

Rgb project(const std::vector<Rgb>& weights, const std::vector<double>& values) {
  Rgb x{0, 0, 0};
  for (size_t i = 0; i < values.size(); ++i)
    for (size_t c = 0; c < 3; ++c) x[c] += weights[i][c] * values[i];
  return x;
}

TEST(AtmosphereSpectrum, SampledWavelengthsAreTheChannelsOrEvenlySpread) {
  EXPECT_EQ(sampled_wavelengths(3), channels());
  const std::vector<double> w = sampled_wavelengths(15);
  ASSERT_EQ(w.size(), 15u);
  EXPECT_DOUBLE_EQ(w.front(), 400.0);
  EXPECT_DOUBLE_EQ(w.back(), 700.0);
  for (size_t i = 1; i < w.size(); ++i) EXPECT_NEAR(w[i] - w[i - 1], 300.0 / 14.0, 1e-9);
  EXPECT_THROW(sampled_wavelengths(4), std::invalid_argument);
  EXPECT_THROW(sampled_wavelengths(2), std::invalid_argument);
}

TEST(AtmosphereSpectrum, ProjectionAtTheChannelWavelengthsIsTheIdentity) {
  const std::vector<Rgb> w = channel_projection(channels());
  for (size_t i = 0; i < 3; ++i)
    for (size_t c = 0; c < 3; ++c) EXPECT_NEAR(w[i][c], i == c ? 1.0 : 0.0, 1e-9) << i << " " << c;
}

TEST(AtmosphereSpectrum, ProjectionKeepsTheXyzOfTheSampledSpectrum) {
  const std::vector<double> nm = sampled_wavelengths(15);
  const std::vector<Rgb> weights = channel_projection(nm);
  // A flat spectrum is flat in the channels.
  const Rgb flat = project(weights, std::vector<double>(nm.size(), 1.0));
  for (size_t c = 0; c < 3; ++c) EXPECT_NEAR(flat[c], 1.0, 2e-3) << c;
  // A blue sky (lambda^-4 times a ramp) and a sunset (rising to the red): the
  // channel values' reconstruction has the samples' XYZ, and luminance through the
  // renderer's channel weights is the samples' luminance.
  for (int kind = 0; kind < 2; ++kind) {
    std::vector<double> v(nm.size());
    for (size_t i = 0; i < nm.size(); ++i)
      v[i] = kind == 0 ? std::pow(550.0 / nm[i], 4.0) * (0.8 + 0.4 * (nm[i] - 400.0) / 300.0)
                       : std::exp((nm[i] - 700.0) / 60.0);
    const Rgb x = project(weights, v);
    const Rgb want = xyz(nm, v), got = xyz(channels(), {x[0], x[1], x[2]});
    for (size_t j = 0; j < 3; ++j) EXPECT_NEAR(got[j], want[j], 2e-3 * want[1]) << "kind " << kind << " xyz " << j;
    const Rgb k = radiance_to_luminance();
    EXPECT_NEAR(k[0] * x[0] + k[1] * x[1] + k[2] * x[2], 683.0 * want[1], 3e-3 * 683.0 * want[1]) << kind;
  }
}

TEST(AtmosphereSpectrum, ParametersAtABandFollowTheirLaws) {
  const AtmosphereParameters p = earth();
  const AtmosphereParameters same = parameters_at(p, k_default_wavelengths_nm);
  for (size_t c = 0; c < 3; ++c) {
    EXPECT_NEAR(same.rayleigh_scattering[c], p.rayleigh_scattering[c], 1e-12 * p.rayleigh_scattering[c]);
    EXPECT_NEAR(same.absorption_extinction[c], p.absorption_extinction[c], 1e-12);
    EXPECT_NEAR(same.solar_irradiance[c], p.solar_irradiance[c], 1e-12);
  }
  const AtmosphereParameters q = parameters_at(p, {400.0, 500.0, 700.0});
  // Rayleigh: the default samples follow lambda^-4 (to their 4 digits).
  EXPECT_NEAR(q.rayleigh_scattering[0], 13.558e-6 * std::pow(550.0 / 400.0, 4.0), 2e-3 * q.rayleigh_scattering[0]);
  EXPECT_NEAR(q.rayleigh_scattering[2], 13.558e-6 * std::pow(550.0 / 700.0, 4.0), 2e-3 * q.rayleigh_scattering[2]);
  // Grey Mie stays grey; irradiance and albedo are piecewise linear, constant beyond the ends.
  EXPECT_NEAR(q.mie_extinction[0], 4.44e-6, 1e-15);
  EXPECT_NEAR(q.solar_irradiance[0], 1.91198, 1e-12);
  EXPECT_NEAR(q.solar_irradiance[1], 1.8504 + (500.0 - 550.0) / (440.0 - 550.0) * (1.91198 - 1.8504), 1e-9);
  EXPECT_NEAR(q.solar_irradiance[2], 1.474, 1e-12);
  // Ozone between 550 and 680 nm falls as the power law through the two samples.
  const double k = std::log(0.650 / 1.881) / std::log(680.0 / 550.0);
  EXPECT_NEAR(q.absorption_extinction[2], 0.650e-6 * std::pow(700.0 / 680.0, k), 1e-12);
  validate(q);
}

TEST(AtmosphereSpectrum, LuminanceCurveIsThePhotopicCurve) {
  EXPECT_NEAR(cie_1931(1, 555.0), 1.0, 0.03);
  EXPECT_LT(cie_1931(1, 400.0), 0.01);
  EXPECT_LT(cie_1931(1, 700.0), 0.01);
  EXPECT_GT(cie_1931(2, 445.0), 1.6);  // z-bar peaks at ~1.78 near 445 nm
}

}  // namespace
}  // namespace skyglass::atmosphere
