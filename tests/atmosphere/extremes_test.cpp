// Extremes: every LUT texel and every sky query result (the `skyglass sky`
// quantities, through the same query shader) is finite and non-negative, for the
// default, a very thin (Rayleigh x 0.01) and a very dense (Mie x 50) atmosphere,
// and a 1 km-visibility haze (Mie x 50 is only ~17 km visibility by Koschmieder,
// so the "~1 km" haze is checked separately), small fp16 tables, 4 orders.
// Grid: altitudes 0 m, 1 mm, 1 m, 1 km, top - 1 m, top, 100 km, 1000 km;
// view zenith 0..180 deg in 1 deg steps, plus 90 +- 1e-4 deg and, for each
// altitude, the ground horizon and (above the top) the top-of-atmosphere tangent,
// each exactly and +- 1e-4 deg; sun zenith 0..180 deg in 1 deg steps; view-sun
// azimuth 0, 90 and 180 deg.
#include "tests/atmosphere/atmosphere_test_support.hpp"

namespace skyglass::test {
namespace {

class AtmosphereExtremesTest : public AtmosphereGpuTest {};

constexpr double k_deg = 180.0 / 3.14159265358979323846;

atmo::LutSettings extreme_settings() { return small_lut_settings(4); }

std::vector<glm::vec4> extreme_queries(const atmo::AtmosphereParameters& p) {
  const double top_m = p.top_radius_m - p.bottom_radius_m;
  std::vector<glm::vec4> q;
  for (double alt : {0.0, 1e-3, 1.0, 1e3, top_m - 1.0, top_m, 100e3, 1000e3}) {
    std::vector<double> zeniths;
    for (int i = 0; i <= 180; ++i) zeniths.push_back(i);
    for (double d : {-1e-4, 1e-4}) zeniths.push_back(90.0 + d);
    const double r = p.bottom_radius_m + alt;
    for (double radius : {p.bottom_radius_m, p.top_radius_m}) {
      if (r < radius) continue;
      const double horizon = 180.0 - std::asin(std::min(radius / r, 1.0)) * k_deg;  // tangent to the sphere
      for (double d : {-1e-4, 0.0, 1e-4}) zeniths.push_back(std::clamp(horizon + d, 0.0, 180.0));
    }
    for (double vz : zeniths)
      for (int sz = 0; sz <= 180; ++sz)
        for (float az : {0.0f, 90.0f, 180.0f}) q.push_back({float(alt), float(vz), float(sz), az});
  }
  return q;
}

struct Count {
  size_t checked = 0, bad = 0;
  void add(float v) {
    ++checked;
    bad += !(std::isfinite(v) && v >= 0.0f);
  }
};

void check(const std::string& name, const atmo::AtmosphereParameters& p, const pa::PrecomputeRun& r,
           const std::vector<glm::vec4>& queries, size_t& total_bad) {
  Count texels, results;
  for (const pa::HostTable* t : {&r.tables->transmittance, &r.tables->scattering, &r.tables->single_mie,
                                 &r.tables->irradiance})
    for (size_t i = 0; i < t->rgba.size(); i += 4)
      for (int c = 0; c < 3; ++c) texels.add(t->rgba[i + size_t(c)]);
  size_t printed = 0;
  for (size_t i = 0; i < queries.size(); ++i) {
    const size_t bad_before = results.bad;
    for (uint32_t v = 0; v < 4; ++v)  // radiance + luminance, transmittance, sun and sky irradiance
      for (int c = 0; c < (v == 0 ? 4 : 3); ++c) results.add(r.results[5 * i + v][c]);
    if (results.bad != bad_before && printed++ < 10)
      std::printf("  bad: alt %.4g m, view %.6f, sun %.0f, az %.0f\n", double(queries[i].x), double(queries[i].y),
                  double(queries[i].z), double(queries[i].w));
  }
  std::printf("%-8s (visibility %.2f km): %zu table values, %zu bad; %zu queries (%zu values), %zu bad\n",
              name.c_str(), atmo::visibility_km(p), texels.checked, texels.bad, queries.size(), results.checked,
              results.bad);
  EXPECT_EQ(texels.bad, 0u) << name;
  EXPECT_EQ(results.bad, 0u) << name;
  total_bad += texels.bad + results.bad;
}

TEST_F(AtmosphereExtremesTest, EveryTexelAndQueryIsFiniteAndNonNegative) {
  atmo::AtmosphereParameters thin = atmo::earth(), dense = atmo::earth();
  for (int c = 0; c < 3; ++c) {
    thin.rayleigh_scattering[size_t(c)] *= 0.01;
    dense.mie_scattering[size_t(c)] *= 50;
    dense.mie_extinction[size_t(c)] *= 50;
  }
  const atmo::AtmosphereParameters haze = atmo::with_visibility_km(atmo::earth(), 1.0);
  size_t total_bad = 0, configurations = 0;
  for (const auto& [name, p] : {std::pair{std::string("default"), atmo::earth()}, std::pair{std::string("thin"), thin},
                                std::pair{std::string("dense"), dense}, std::pair{std::string("haze1km"), haze}}) {
    pa::RunRequest request;
    request.read_tables = true;
    request.queries = extreme_queries(p);
    const pa::PrecomputeRun r = run(p, extreme_settings(), request);
    ASSERT_TRUE(r.tables);
    ASSERT_EQ(r.results.size(), request.queries.size() * pa::SkyQueryNode::k_vec4_per_result);
    check(name, p, r, request.queries, total_bad);
    configurations += request.queries.size();
  }
  std::printf("extremes (atmosphere LUTs): %zu query configurations in 4 atmospheres, "
              "%zu non-finite or negative values\n",
              configurations, total_bad);
}

}  // namespace
}  // namespace skyglass::test
