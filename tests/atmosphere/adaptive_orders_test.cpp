// Adaptive orders (LutSettings::adaptive): the precompute measures the largest
// relative contribution of each order >= 2 over all texels and stops at the first
// one below epsilon. Small tables; one executor per run (fresh caches).
#include "tests/atmosphere/atmosphere_test_support.hpp"

namespace skyglass::test {
namespace {

class AtmosphereAdaptiveOrdersTest : public AtmosphereGpuTest {
 protected:
  static atmo::LutSettings adaptive(double epsilon, uint32_t max_orders) {
    atmo::LutSettings s = small_settings(1);
    s.adaptive = true;
    s.epsilon = epsilon;
    s.max_orders = max_orders;
    return s;
  }
  static pa::RunRequest tables() {
    pa::RunRequest r;
    r.read_tables = true;
    return r;
  }
};

TEST_F(AtmosphereAdaptiveOrdersTest, LargeEpsilonStopsAtTwoAndTinyEpsilonRunsToTheCap) {
  const pa::PrecomputeRun coarse = run(atmo::earth(), adaptive(1e3, 5), tables());
  EXPECT_EQ(coarse.orders, 2u);
  ASSERT_EQ(coarse.order_contributions.size(), 1u);
  EXPECT_LT(coarse.order_contributions[0], 1e3);

  const pa::PrecomputeRun fine = run(atmo::earth(), adaptive(1e-12, 4), tables());
  EXPECT_EQ(fine.orders, 4u);
  ASSERT_EQ(fine.order_contributions.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    std::printf("[ orders ] order %zu: largest relative contribution %.4e\n", k + 2, fine.order_contributions[k]);
    EXPECT_TRUE(std::isfinite(fine.order_contributions[k]) && fine.order_contributions[k] > 0.0);
  }
  // Thin air: each order adds less than the one before (physics_test checks the sums).
  EXPECT_LT(fine.order_contributions[1], fine.order_contributions[0]);
  EXPECT_LT(fine.order_contributions[2], fine.order_contributions[1]);
  // The measured order-2 contribution does not depend on epsilon.
  EXPECT_DOUBLE_EQ(fine.order_contributions[0], coarse.order_contributions[0]);
}

TEST_F(AtmosphereAdaptiveOrdersTest, StopsAtTheFirstOrderBelowEpsilonAndMatchesFixedOrders) {
  // Find the contributions first, then pick epsilon between orders 3 and 4.
  const pa::PrecomputeRun probe = run(atmo::earth(), adaptive(1e-12, 4), tables());
  ASSERT_EQ(probe.order_contributions.size(), 3u);
  const double epsilon = std::sqrt(probe.order_contributions[1] * probe.order_contributions[2]);
  const pa::PrecomputeRun a = run(atmo::earth(), adaptive(epsilon, 8), tables());
  EXPECT_EQ(a.orders, 4u) << "epsilon " << epsilon;
  EXPECT_EQ(a.order_contributions.size(), 3u);

  // One frame per order over cached earlier orders gives the same tables as one
  // frame of four fixed orders (the same dispatches, in the same order).
  atmo::LutSettings fixed = small_settings(4);
  const pa::PrecomputeRun f = run(atmo::earth(), fixed, tables());
  ASSERT_TRUE(a.tables && f.tables);
  ASSERT_EQ(a.tables->scattering.rgba.size(), f.tables->scattering.rgba.size());
  size_t differ = 0;
  for (size_t i = 0; i < f.tables->scattering.rgba.size(); ++i)
    differ += a.tables->scattering.rgba[i] != f.tables->scattering.rgba[i];
  for (size_t i = 0; i < f.tables->irradiance.rgba.size(); ++i)
    differ += a.tables->irradiance.rgba[i] != f.tables->irradiance.rgba[i];
  EXPECT_EQ(differ, 0u);
}

TEST_F(AtmosphereAdaptiveOrdersTest, SecondFrameRunsNoPrecomputeAndAddUsesTheResolvedCount) {
  pa::AtmosphereLuts luts(ctx());
  luts.configure(atmo::earth(), adaptive(1e3, 5));
  rg::Executor executor(ctx());
  pa::SkyQueryNode query(ctx());
  {
    rg::RenderGraph g;
    EXPECT_THROW((void)luts.add(g), std::logic_error);  // not measured yet
  }
  pa::RunRequest request;
  request.queries = {{1000.0f, 70.0f, 60.0f, 30.0f}};
  const pa::PrecomputeRun first = pa::run_frame(ctx(), executor, luts, &query, request);
  EXPECT_EQ(first.orders, 2u);
  EXPECT_EQ(luts.adaptive_orders(), 2u);
  const pa::PrecomputeRun second = pa::run_frame(ctx(), executor, luts, &query, request);
  EXPECT_EQ(second.orders, 2u);
  EXPECT_TRUE(second.order_contributions.empty());
  for (const auto& p : second.stats.passes) EXPECT_EQ(p.name, "atmosphere.query");
  EXPECT_EQ(first.results[0], second.results[0]);
  // New parameters: the count is measured again.
  atmo::AtmosphereParameters p = atmo::earth();
  p.ground_albedo = {0.3, 0.3, 0.3};
  luts.configure(p, adaptive(1e3, 5));
  EXPECT_EQ(luts.adaptive_orders(), 0u);
}

}  // namespace
}  // namespace skyglass::test
