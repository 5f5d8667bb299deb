// More than three wavelengths on the GPU (LutSettings::wavelengths > 3): one
// precomputation per band of three wavelengths, projected onto the channels
// (engine/atmosphere/spectrum.hpp, passes/atmosphere/spectral_projection_node).
#include "engine/atmosphere/spectrum.hpp"
#include "tests/atmosphere/atmosphere_test_support.hpp"
#include "tests/atmosphere/cpu_reference.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>

namespace skyglass::test {
namespace {

class AtmosphereWavelengthsTest : public AtmosphereGpuTest {};

// Single scattering of 6 wavelengths (two bands, default tables) against the CPU
// integrator run at each band's parameters and projected with the same weights:
// checks the band parameters, the per-band pipelines and the projection pass.
TEST_F(AtmosphereWavelengthsTest, SingleScatteringIsTheProjectedCpuReference) {
  const atmo::AtmosphereParameters p = atmo::earth();
  atmo::LutSettings s;
  s.orders = 1;
  s.wavelengths = 6;
  const std::vector<double> nm = atmo::sampled_wavelengths(s.wavelengths);
  const std::vector<atmo::Rgb> weights = atmo::channel_projection(nm);
  const double mu_s_min = atmo::resolved_mu_s_min(p, false);
  std::vector<ReferenceAtmosphere> bands;
  for (size_t b = 0; b < nm.size() / 3; ++b)
    bands.emplace_back(atmo::parameters_at(p, {nm[3 * b], nm[3 * b + 1], nm[3 * b + 2]}), mu_s_min);

  // Sun well above the horizon (between-texel errors there are ~1 %, see
  // single_scattering_test.cpp), views anywhere.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  pa::RunRequest request;
  request.mode = pa::QueryMode::Lookup;
  struct Q {
    double r, mu, mu_s, nu;
  };
  // A constant count, not qs.size(), sizes the vectors below: with qs.size()
  // GCC 12 at -O3 sees a possible zero-length vector and reports a false
  // -Warray-bounds on its zero fill.
  constexpr size_t k_queries = 300;
  std::vector<Q> qs;
  const double bottom = p.bottom_radius_m / 1000.0;
  for (size_t i = 0; i < k_queries; ++i) {
    Q q;
    q.r = bottom + 0.01 + 30.0 * std::pow(u(rng), 2.0);
    q.mu = 2 * u(rng) - 1;
    q.mu_s = 0.2 + 0.8 * u(rng);
    const double spread = std::sqrt((1 - q.mu * q.mu) * (1 - q.mu_s * q.mu_s));
    q.nu = q.mu * q.mu_s + spread * (2 * u(rng) - 1);
    q = {double(float(q.r)), double(float(q.mu)), double(float(q.mu_s)), double(float(q.nu))};
    qs.push_back(q);
    request.queries.push_back({float(q.r), float(q.mu), float(q.mu_s), float(q.nu)});
  }
  const pa::PrecomputeRun out = run(p, s, request);

  std::vector<double> want_r(k_queries * 3), want_m(k_queries * 3);
  double max_r[3] = {0, 0, 0}, max_m[3] = {0, 0, 0};
  for (size_t i = 0; i < qs.size(); ++i) {
    for (size_t b = 0; b < bands.size(); ++b) {
      Spectrum ray, mie;
      bands[b].single_scattering(qs[i].r, qs[i].mu, qs[i].mu_s, qs[i].nu, bands[b].hits_ground(qs[i].r, qs[i].mu),
                                 ray, mie, 64);
      for (size_t k = 0; k < 3; ++k)
        for (size_t c = 0; c < 3; ++c) {
          want_r[3 * i + c] += weights[3 * b + k][c] * ray.v[k];
          want_m[3 * i + c] += weights[3 * b + k][c] * mie.v[k];
        }
    }
    for (size_t c = 0; c < 3; ++c) {
      max_r[c] = std::max(max_r[c], want_r[3 * i + c]);
      max_m[c] = std::max(max_m[c], want_m[3 * i + c]);
    }
  }
  std::vector<double> e;
  for (size_t i = 0; i < qs.size(); ++i)
    for (size_t c = 0; c < 3; ++c) {
      const double gr = out.results[5 * i + 1][int(c)], gm = out.results[5 * i + 2][int(c)];
      e.push_back(std::abs(gr - want_r[3 * i + c]) / std::max(want_r[3 * i + c], 1e-3 * max_r[c]));
      e.push_back(std::abs(gm - want_m[3 * i + c]) / std::max(want_m[3 * i + c], 1e-3 * max_m[c]));
    }
  if (std::getenv("SKYGLASS_ATMO_DEBUG"))
    for (size_t i = 0; i < 8; ++i)
      std::printf("q %zu: ray gpu %.4e %.4e %.4e want %.4e %.4e %.4e | mie gpu %.4e %.4e %.4e want %.4e %.4e %.4e\n", i,
                  out.results[5 * i + 1].x, out.results[5 * i + 1].y, out.results[5 * i + 1].z, want_r[3 * i],
                  want_r[3 * i + 1], want_r[3 * i + 2], out.results[5 * i + 2].x, out.results[5 * i + 2].y,
                  out.results[5 * i + 2].z, want_m[3 * i], want_m[3 * i + 1], want_m[3 * i + 2]);
  const ErrorStats stats = ErrorStats::of(e);
  stats.print("6 wavelengths, single scattering vs projected CPU reference");
  EXPECT_LE(stats.mean, 5e-3);
  EXPECT_LE(stats.p99, 3e-2);
}

// Daylight sky luminance with 6 wavelengths stays within a few % of 3 (both
// sample the same smooth spectrum); the sunset sky, where the spectrum is far
// from the three samples' reconstruction, is what moves. Every band node is
// cached: an unchanged frame runs no precomputation, a new ground albedo reruns
// only the nodes after single scattering, in every band.
TEST_F(AtmosphereWavelengthsTest, DaylightAgreesWithThreeAndEveryBandCaches) {
  const atmo::AtmosphereParameters p = atmo::earth();
  atmo::LutSettings s = small_lut_settings(3);
  pa::RunRequest request;
  for (float sun : {30.0f, 60.0f})
    for (float view : {0.0f, 45.0f, 80.0f, 120.0f}) request.queries.push_back({2.0f, view, sun, 90.0f});

  const pa::PrecomputeRun three = run(p, s, request);
  s.wavelengths = 6;
  pa::AtmosphereLuts luts(ctx());
  pa::SkyQueryNode query(ctx());
  rg::Executor executor(ctx());
  luts.configure(p, s);
  const pa::PrecomputeRun six = pa::run_frame(ctx(), executor, luts, &query, request);
  for (size_t i = 0; i < request.queries.size(); ++i) {
    const double l3 = three.results[5 * i][3], l6 = six.results[5 * i][3];
    EXPECT_GT(l6, 0.0);
    EXPECT_NEAR(l6 / l3, 1.0, 0.05) << "sun " << request.queries[i].z << " view " << request.queries[i].y;
  }
  const auto band_passes = [](const rg::FrameStats& stats) {
    std::vector<std::string> n;
    for (const auto& pass : stats.passes)
      if (pass.name.rfind("atmosphere.band", 0) == 0 || pass.name.rfind("atmosphere.spectral", 0) == 0) n.push_back(pass.name);
    return n;
  };
  EXPECT_FALSE(band_passes(six.stats).empty());
  const pa::PrecomputeRun again = pa::run_frame(ctx(), executor, luts, &query, request);
  EXPECT_TRUE(band_passes(again.stats).empty()) << band_passes(again.stats).front();
  for (size_t i = 0; i < request.queries.size(); ++i) EXPECT_EQ(again.results[5 * i][3], six.results[5 * i][3]);

  atmo::AtmosphereParameters brighter = p;
  brighter.ground_albedo = {0.3, 0.3, 0.3};
  luts.configure(brighter, s);
  const pa::PrecomputeRun albedo = pa::run_frame(ctx(), executor, luts, &query, request);
  const std::vector<std::string> ran = band_passes(albedo.stats);
  for (int b = 0; b < 2; ++b) {
    const std::string prefix = "atmosphere.band" + std::to_string(b);
    EXPECT_EQ(std::count(ran.begin(), ran.end(), prefix + ".single_scattering"), 0);
    EXPECT_EQ(std::count(ran.begin(), ran.end(), prefix + ".multiple_scattering.2"), 1);
    EXPECT_EQ(std::count(ran.begin(), ran.end(), "atmosphere.spectral_projection." + std::to_string(b)), 1);
  }
  EXPECT_GT(albedo.results[5 * 3][3], six.results[5 * 3][3]) << "the ground-looking view sees the brighter ground";
}

}  // namespace
}  // namespace skyglass::test
