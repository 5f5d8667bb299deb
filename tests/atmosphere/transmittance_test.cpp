// Transmittance LUT vs the CPU optical-depth integrator: at texel centres (read
// back) and between texels (through the renderer's lookup function).
#include "tests/atmosphere/atmosphere_test_support.hpp"
#include "tests/atmosphere/cpu_reference.hpp"
#include "tests/atmosphere/table_coords.hpp"

#include <cstdlib>

namespace skyglass::test {
namespace {

class AtmosphereTransmittanceTest : public AtmosphereGpuTest {};

// Relative, with a floor of 1e-4: below it the query's float transmittance (~1 - 1e-7)
// cannot carry the depth, and the error in T is < 1e-8 anyway.
double depth_error(double od_gpu, double od_ref) { return std::abs(od_gpu - od_ref) / std::max(od_ref, 1e-4); }

TEST_F(AtmosphereTransmittanceTest, MatchesReferenceOpticalDepth) {
  const atmo::AtmosphereParameters p = atmo::earth();
  atmo::LutSettings s = small_settings(1);
  const ReferenceAtmosphere ref(p, atmo::resolved_mu_s_min(p, false));
  const TableGeometry geo{ref.bottom(), ref.top(), ref.mu_s_min()};

  // Between texels: altitude x mu, mu dense near the horizon (angles from it on a log scale).
  pa::RunRequest request;
  request.read_tables = true;
  request.mode = pa::QueryMode::Lookup;
  std::vector<std::pair<double, double>> points;
  for (double alt : {0.0, 0.001, 0.05, 0.3, 1.0, 2.5, 7.0, 15.0, 33.0, 59.999}) {
    const double r = ref.bottom() + alt;
    const double h_angle = std::acos(ref.horizon_mu(r));
    for (int i = 0; i <= 60; ++i) {
      const double above = std::pow(10.0, -4.0 + 4.3 * i / 60.0);  // 1e-4 .. 2 rad above the horizon
      const double mu = std::cos(std::max(h_angle - above, 0.0));
      // The GPU sees float inputs: the reference uses the same rounded values.
      points.push_back({double(float(r)), double(float(mu))});
      request.queries.push_back({float(r), float(mu), 0.5f, 0.0f});
    }
  }
  const pa::PrecomputeRun run_result = run(p, s, request);
  const pa::HostTable& t = run_result.tables->transmittance;

  std::vector<double> centre;
  for (uint32_t y = 0; y < t.height; ++y)
    for (uint32_t x = 0; x < t.width; ++x) {
      double r, mu;
      geo.transmittance_texel(x, y, t.width, t.height, r, mu);
      const Spectrum od = ref.optical_depth_to_top(r, mu, 128);
      for (int c = 0; c < 3; ++c) centre.push_back(depth_error(t.rgba[4 * (y * t.width + x) + c], od.v[c]));
    }
  const ErrorStats cs = ErrorStats::of(centre);
  cs.print("transmittance optical depth, texel centres (rel)");
  EXPECT_LE(cs.max, 1e-3);

  std::vector<double> between;
  for (size_t i = 0; i < points.size(); ++i) {
    const Spectrum od = ref.optical_depth_to_top(points[i].first, points[i].second, 128);
    for (int c = 0; c < 3; ++c)
      between.push_back(depth_error(-std::log(std::max(double(run_result.results[5 * i][c]), 1e-38)), od.v[c]));
    if (std::getenv("SKYGLASS_ATMO_DEBUG") && between.back() > 0.01)
      std::printf("r %.6f mu %.7f: gpu T %.5e ref od %.5e\n", points[i].first, points[i].second,
                  double(run_result.results[5 * i][2]), od.v[2]);
  }
  const ErrorStats bs = ErrorStats::of(between);
  bs.print("transmittance optical depth, between texels (rel)");
  EXPECT_LE(bs.max, 0.01);  // stated in the note; the texel-centre limit is the target
}

TEST_F(AtmosphereTransmittanceTest, IsInUnitRangeAndMonotonicAlongRays) {
  const atmo::AtmosphereParameters p = atmo::earth();
  const ReferenceAtmosphere ref(p, -0.2);
  pa::RunRequest request;
  request.mode = pa::QueryMode::Lookup;
  request.read_tables = true;
  const int steps = 64;
  for (double alt : {0.0, 1.0, 10.0})
    for (double mu0 : {1.0, 0.5, 0.1, 0.0, -0.02})
      for (int i = 0; i <= steps; ++i) {
        const double r0 = ref.bottom() + alt;
        if (ref.hits_ground(r0, mu0)) continue;
        const double d = ref.distance_to_top(r0, mu0) * i / steps;
        const double r = std::sqrt(d * d + 2 * r0 * mu0 * d + r0 * r0);
        request.queries.push_back({float(r), float(std::clamp((r0 * mu0 + d) / r, -1.0, 1.0)), 0.5f, 0.0f});
      }
  const pa::PrecomputeRun out = run(p, small_settings(1), request);
  size_t outside = 0;  // the table holds optical depth: T = exp(-depth) is in [0, 1] iff depth >= 0
  for (float v : out.tables->transmittance.rgba) outside += !(v >= 0.0f && std::isfinite(v));
  EXPECT_EQ(outside, 0u);
  size_t rays = request.queries.size() / (steps + 1), bad = 0;
  for (size_t ray = 0; ray < rays; ++ray)
    for (int i = 1; i <= steps; ++i)
      for (int c = 0; c < 3; ++c)  // moving towards the top, less air is left: T to the top grows
        bad += out.results[5 * (ray * (steps + 1) + i)][c] < out.results[5 * (ray * (steps + 1) + i - 1)][c] - 1e-6f;
  EXPECT_EQ(bad, 0u);
}

}  // namespace
}  // namespace skyglass::test
