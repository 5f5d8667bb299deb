// Lens models on the CPU: OpenCV's formulas on hand-computed points, the
// inversion round trip over the image, and the warp map's geometry.
#include "engine/api/lens.hpp"
#include "skyglass/error.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace skyglass;

constexpr Intrinsics k_k{300.0, 290.0, 319.5, 239.5};

TEST(ApiLens, BrownConradyMatchesOpenCvsFormula) {
  const Distortion d{LensModel::BrownConrady, -0.28, 0.07, 0.01, 0.0, 0.001, -0.0005};
  // Camera point (0.5, -0.3, 1): x = 0.5, y = -0.3, r2 = 0.34.
  const double r2 = 0.34, radial = 1 - 0.28 * r2 + 0.07 * r2 * r2 + 0.01 * r2 * r2 * r2;
  const double xd = 0.5 * radial + 2 * 0.001 * 0.5 * -0.3 + -0.0005 * (r2 + 2 * 0.25);
  const double yd = -0.3 * radial + 0.001 * (r2 + 2 * 0.09) + 2 * -0.0005 * 0.5 * -0.3;
  const auto uv = project_point(k_k, d, {0.5, -0.3, 1.0});
  ASSERT_TRUE(uv);
  EXPECT_NEAR((*uv)[0], 300.0 * xd + 319.5, 1e-9);
  EXPECT_NEAR((*uv)[1], 290.0 * yd + 239.5, 1e-9);
  EXPECT_FALSE(project_point(k_k, d, {0.0, 0.0, -1.0}));
}

TEST(ApiLens, KannalaBrandtMatchesOpenCvsFormula) {
  const Distortion d{LensModel::KannalaBrandt, 0.05, -0.01, 0.002, -0.0003};
  const double r = std::sqrt(0.8 * 0.8 + 0.6 * 0.6), theta = std::atan(r);
  const double t2 = theta * theta;
  const double theta_d = theta * (1 + 0.05 * t2 - 0.01 * t2 * t2 + 0.002 * t2 * t2 * t2 - 0.0003 * t2 * t2 * t2 * t2);
  const auto uv = project_point(k_k, d, {0.8, 0.6, 1.0});
  ASSERT_TRUE(uv);
  EXPECT_NEAR((*uv)[0], 300.0 * 0.8 * theta_d / r + 319.5, 1e-9);
  EXPECT_NEAR((*uv)[1], 290.0 * 0.6 * theta_d / r + 239.5, 1e-9);
}

TEST(ApiLens, UndistortInvertsDistortOverTheImage) {
  for (const Distortion d : {Distortion{LensModel::BrownConrady, -0.28, 0.07, 0.01, 0.0, 0.001, -0.0005},
                             Distortion{LensModel::BrownConrady, 0.1, 0.02, 0.0, 0.0, -0.002, 0.001},
                             Distortion{LensModel::KannalaBrandt, 0.05, -0.01, 0.002, -0.0003}}) {
    size_t inverted = 0;
    for (double v = 0; v < 480; v += 7.3)
      for (double u = 0; u < 640; u += 7.3) {
        const glm::dvec2 q((u - k_k.cx) / k_k.fx, (v - k_k.cy) / k_k.fy);
        const std::optional<glm::dvec2> p = api::undistort(d, q);
        if (!p) continue;
        ++inverted;
        EXPECT_LT(glm::length(api::distort(d, *p) - q), 1e-9);
      }
    EXPECT_GT(inverted, 5000u) << int(d.model);
  }
}

TEST(ApiLens, WarpMapPointsEachPixelAtItsRay) {
  const Distortion d{LensModel::BrownConrady, -0.28, 0.07, 0.01, 0.0, 0.001, -0.0005};
  const api::LensWarp w = api::make_lens_warp(k_k, d, 640, 480);
  ASSERT_EQ(w.map->size(), size_t(640) * 480);
  EXPECT_LE(w.source_width, 2u * 640 + 3);
  EXPECT_LE(w.source_height, 2u * 480 + 3);
  size_t inside = 0;
  for (uint32_t v = 0; v < 480; v += 13)
    for (uint32_t u = 0; u < 640; u += 13) {
      const glm::vec2 s = (*w.map)[v * 640 + u];
      if (s.x < 0.0f) continue;
      ++inside;
      EXPECT_LE(s.x, float(w.source_width - 1));
      EXPECT_LE(s.y, float(w.source_height - 1));
      // The source pixel's ray projects back to this output pixel.
      const glm::dvec2 ray((s.x - w.source.cx) / w.source.fx, (s.y - w.source.cy) / w.source.fy);
      const auto uv = project_point(k_k, d, {ray.x, ray.y, 1.0});
      ASSERT_TRUE(uv);
      EXPECT_NEAR((*uv)[0], u, 1e-3);
      EXPECT_NEAR((*uv)[1], v, 1e-3);
    }
  EXPECT_GT(inside, 1700u);
  // Every ray more than 80 degrees off the axis: nothing to render.
  EXPECT_THROW(
      api::make_lens_warp(Intrinsics{1.0, 1.0, 2000.0, 2000.0}, Distortion{LensModel::KannalaBrandt}, 640, 480), Error);
}

}  // namespace
