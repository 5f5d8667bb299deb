// Default-size precomputation once: every pass runs, per-pass times are printed.
#include "tests/atmosphere/atmosphere_test_support.hpp"

namespace skyglass::test {
namespace {

class AtmosphereSmokeTest : public AtmosphereGpuTest {};

TEST_F(AtmosphereSmokeTest, DefaultSizeFourOrdersRunsEveryNode) {
  pa::RunRequest request;
  request.time_each_pass = true;
  request.read_tables = true;
  const pa::PrecomputeRun r = run(atmo::earth(), atmo::LutSettings{}, request);
  for (const auto& p : r.stats.passes) std::printf("%-40s %9.1f ms\n", p.name.c_str(), p.wall_ms);
  ASSERT_TRUE(r.tables);
  size_t bad = 0;
  for (const pa::HostTable* t : {&r.tables->transmittance, &r.tables->scattering, &r.tables->single_mie,
                                 &r.tables->irradiance})
    for (float v : t->rgba) bad += !(std::isfinite(v) && v >= 0.0f);
  EXPECT_EQ(bad, 0u);
}

}  // namespace
}  // namespace skyglass::test
