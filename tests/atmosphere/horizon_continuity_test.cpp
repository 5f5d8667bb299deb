// The sky query at the horizon from the ground: a horizontal view ray from
// exactly 0 m is tangent to the planet and sees the bright horizon sky, as its
// neighbour just above does (and as Bruneton's reference does), instead of
// being taken for a ray into the ground. A ray just below is a ground ray.
#include "tests/atmosphere/atmosphere_test_support.hpp"

#include <gtest/gtest.h>

namespace skyglass::test {
namespace {

class AtmosphereHorizonTest : public AtmosphereGpuTest {};

TEST_F(AtmosphereHorizonTest, AHorizontalRayFromTheGroundSeesTheHorizonSky) {
  pa::RunRequest request;
  for (const float sun_zenith : {45.0f, 85.0f})
    for (const float view_zenith : {89.99f, 90.0f, 90.01f})
      for (const float altitude : {0.0f, 1.0f}) request.queries.emplace_back(altitude, view_zenith, sun_zenith, 0.0f);
  const pa::PrecomputeRun r = run(atmo::earth(), small_settings(4), request);
  ASSERT_EQ(r.results.size(), request.queries.size() * pa::SkyQueryNode::k_vec4_per_result);
  const auto luminance = [&](size_t i) { return double(r.results[pa::SkyQueryNode::k_vec4_per_result * i].w); };
  for (size_t sun = 0; sun < 2; ++sun) {
    const size_t base = sun * 6;  // per sun: (89.99, 0 m), (89.99, 1 m), (90, 0 m), (90, 1 m), (90.01, 0 m), (90.01, 1 m)
    const double above = luminance(base + 0), horizon = luminance(base + 2), horizon_1m = luminance(base + 3);
    ASSERT_GT(above, 0.0) << "sun zenith " << (sun ? 85 : 45);
    EXPECT_NEAR(horizon, above, 0.02 * above) << "sun zenith " << (sun ? 85 : 45);
    EXPECT_NEAR(horizon, horizon_1m, 0.02 * horizon_1m) << "sun zenith " << (sun ? 85 : 45);
    EXPECT_EQ(luminance(base + 4), 0.0) << "below the horizon from 0 m the ray meets the ground";
  }
}

}  // namespace
}  // namespace skyglass::test
