// The sun's shadow cascades on the CPU (passes/shadow_cascades.hpp): splits,
// what is drawn and what is not, depth ranges that hold every caster, and the
// stabilisation that keeps shadow edges still while the camera moves.
#include "passes/shadow_cascades.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace skyglass::passes {
namespace {

ShadowCamera camera_at(glm::vec3 position) {
  ShadowCamera c;
  c.position = position;
  c.forward = glm::vec3(0.0f, 0.0f, -1.0f);
  const float t = std::tan(glm::radians(30.0f)), a = 16.0f / 9.0f;
  c.corner_rays = {glm::vec3(-t * a, -t, -1.0f), glm::vec3(t * a, -t, -1.0f), glm::vec3(-t * a, t, -1.0f),
                   glm::vec3(t * a, t, -1.0f)};
  return c;
}

scene::Aabb box(glm::vec3 lo, glm::vec3 hi) {
  scene::Aabb b;
  b.extend(lo);
  b.extend(hi);
  return b;
}

ShadowSettings on() {
  ShadowSettings s;
  s.enabled = true;
  return s;
}

const glm::vec3 k_sun = glm::normalize(glm::vec3(0.3f, 0.8f, 0.4f));
const scene::Aabb k_street = box({-50.0f, 0.0f, -160.0f}, {50.0f, 12.0f, 10.0f});
constexpr float k_tan_sun = 0.004651f;  // 0.2665 degrees

TEST(ShadowCascades, SplitsRiseFromNearToTheShadowDistance) {
  ShadowSettings s = on();
  const auto d = cascade_splits(s);
  EXPECT_FLOAT_EQ(d[0], s.near_m);
  EXPECT_FLOAT_EQ(d[s.cascades], s.max_distance_m);
  for (uint32_t i = 0; i < s.cascades; ++i) EXPECT_LT(d[i], d[i + 1]);
  s.split_lambda = 0.0f;  // uniform
  const auto u = cascade_splits(s);
  EXPECT_NEAR(u[2] - u[1], u[1] - u[0], 1e-3f);
  s.split_lambda = 1.0f;  // logarithmic: equal ratios
  const auto l = cascade_splits(s);
  EXPECT_NEAR(l[2] / l[1], l[1] / l[0], 1e-3f);
}

TEST(ShadowCascades, NothingIsDrawnWithShadowsOffAnEmptySceneOrTheSunDown) {
  const ShadowCamera cam = camera_at({0.0f, 2.0f, 0.0f});
  EXPECT_EQ(fit_cascades(ShadowSettings{}, cam, k_sun, k_street, k_tan_sun).drawn_count(), 0u);
  EXPECT_EQ(fit_cascades(on(), cam, k_sun, scene::Aabb{}, k_tan_sun).drawn_count(), 0u);
  const glm::vec3 down = glm::normalize(glm::vec3(0.0f, -0.087f, 1.0f));  // 5 degrees below
  const ShadowCascades none = fit_cascades(on(), cam, down, k_street, k_tan_sun);
  EXPECT_EQ(none.drawn_count(), 0u);
  EXPECT_EQ(none.uniforms.params.x, 0.0f);  // every lookup lit
  // Half the sun's disc still above the horizon: it casts.
  const glm::vec3 setting = glm::normalize(glm::vec3(0.0f, -0.002f, 1.0f));
  EXPECT_GT(fit_cascades(on(), cam, setting, k_street, k_tan_sun).drawn_count(), 0u);
}

TEST(ShadowCascades, SlicesThatHoldNoPartOfTheSceneAreNotDrawn) {
  // A scene that ends 8 m in front of the camera: only the near cascades see it.
  const ShadowCascades c = fit_cascades(on(), camera_at({0.0f, 2.0f, 0.0f}), k_sun,
                                        box({-3.0f, 0.0f, -8.0f}, {3.0f, 2.0f, -1.0f}), k_tan_sun);
  EXPECT_TRUE(c.drawn[0]);
  EXPECT_FALSE(c.drawn[3]);
  EXPECT_LT(c.drawn_count(), 4u);
  EXPECT_EQ(c.uniforms.params.x, 4.0f);  // the lookup still knows all four slices
}

TEST(ShadowCascades, EveryCasterLiesInsideEachCascadesDepthRange) {
  const ShadowCascades c = fit_cascades(on(), camera_at({0.0f, 2.0f, 0.0f}), k_sun, k_street, k_tan_sun);
  ASSERT_EQ(c.drawn_count(), 4u);
  for (uint32_t i = 0; i < 4; ++i)
    for (int k = 0; k < 8; ++k) {
      const glm::vec3 p((k & 1) ? k_street.max.x : k_street.min.x, (k & 2) ? k_street.max.y : k_street.min.y,
                        (k & 4) ? k_street.max.z : k_street.min.z);
      const float z = (c.uniforms.cascade_view_projection[i] * glm::vec4(p, 1.0f)).z;
      EXPECT_GT(z, 0.0f) << i;
      EXPECT_LT(z, 1.0f) << i;
    }
  // Nearer cascades have finer texels.
  for (uint32_t i = 0; i < 3; ++i) EXPECT_LT(c.uniforms.cascade[i].x, c.uniforms.cascade[i + 1].x);
}

// Stabilisation: as the camera moves by 1 cm steps, a fixed world point moves
// within each cascade by whole texels only (or not at all), and the squares keep
// their size, so the rasterised shadow map is the same grid shifted.
TEST(ShadowCascades, MovingTheCameraShiftsTheCascadesByWholeTexels) {
  const glm::vec3 probe(3.0f, 0.0f, -20.0f);
  const ShadowCascades first = fit_cascades(on(), camera_at({0.0f, 2.0f, 0.0f}), k_sun, k_street, k_tan_sun);
  for (int step = 1; step <= 30; ++step) {
    const glm::vec3 eye(0.01f * float(step), 2.0f, -0.01f * float(step));
    const ShadowCascades c = fit_cascades(on(), camera_at(eye), k_sun, k_street, k_tan_sun);
    for (uint32_t i = 0; i < 4; ++i) {
      ASSERT_EQ(c.uniforms.cascade[i].x, first.uniforms.cascade[i].x) << "texel size of cascade " << i;
      const glm::vec2 a(first.uniforms.cascade_view_projection[i] * glm::vec4(probe, 1.0f));
      const glm::vec2 b(c.uniforms.cascade_view_projection[i] * glm::vec4(probe, 1.0f));
      const glm::vec2 texels = (b - a) * (float(on().resolution) * 0.5f);
      EXPECT_NEAR(texels.x, std::round(texels.x), 2e-2f) << "cascade " << i << " step " << step;
      EXPECT_NEAR(texels.y, std::round(texels.y), 2e-2f) << "cascade " << i << " step " << step;
    }
  }
}

TEST(ShadowCascades, CastersOutsideACascadesSquareAreLeftOut) {
  const ShadowCascades c = fit_cascades(on(), camera_at({0.0f, 2.0f, 0.0f}), k_sun, k_street, k_tan_sun);
  EXPECT_TRUE(caster_in_cascade(c, 0, box({-0.5f, 0.0f, -3.0f}, {0.5f, 1.0f, -2.0f})));
  EXPECT_FALSE(caster_in_cascade(c, 0, box({40.0f, 0.0f, -150.0f}, {41.0f, 1.0f, -149.0f})));
  EXPECT_FALSE(caster_in_cascade(c, 0, scene::Aabb{}));
}

}  // namespace
}  // namespace skyglass::passes
