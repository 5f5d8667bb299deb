// The quality benchmark's metrics on synthetic images with known answers:
// identical images score SSIM 1 and infinite PSNR, a uniform offset gives the
// textbook PSNR and RMSE, and noise, blur and contrast loss lower SSIM in the
// order of their strength.
#include "benchmarks/image_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace skyglass::bench {
namespace {

constexpr uint32_t k_w = 64, k_h = 48;

// A textured test image: gradients plus a checkerboard, every channel different.
std::vector<uint8_t> pattern() {
  std::vector<uint8_t> img(size_t(k_w) * k_h * 4);
  for (uint32_t y = 0; y < k_h; ++y)
    for (uint32_t x = 0; x < k_w; ++x) {
      uint8_t* p = &img[(size_t(y) * k_w + x) * 4];
      const int check = ((x / 4 + y / 4) % 2) * 80;
      p[0] = uint8_t(std::min(255u, x * 3 + uint32_t(check)));
      p[1] = uint8_t(std::min(255u, y * 4 + uint32_t(check) / 2));
      p[2] = uint8_t(40 + (x * y) % 150);
      p[3] = 255;
    }
  return img;
}

std::vector<uint8_t> noisy(const std::vector<uint8_t>& img, double sigma, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, sigma);
  std::vector<uint8_t> out = img;
  for (size_t i = 0; i < out.size(); ++i)
    if (i % 4 != 3) out[i] = uint8_t(std::clamp(std::round(double(out[i]) + n(rng)), 0.0, 255.0));
  return out;
}

// 3x3 box blur per channel (edges clamped).
std::vector<uint8_t> blurred(const std::vector<uint8_t>& img) {
  std::vector<uint8_t> out = img;
  for (uint32_t y = 0; y < k_h; ++y)
    for (uint32_t x = 0; x < k_w; ++x)
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const uint32_t sx = uint32_t(std::clamp(int(x) + dx, 0, int(k_w) - 1));
            const uint32_t sy = uint32_t(std::clamp(int(y) + dy, 0, int(k_h) - 1));
            sum += img[(size_t(sy) * k_w + sx) * 4 + size_t(c)];
          }
        out[(size_t(y) * k_w + x) * 4 + size_t(c)] = uint8_t((sum + 4) / 9);
      }
  return out;
}

TEST(ImageMetricsTest, IdenticalImagesScorePerfect) {
  const std::vector<uint8_t> a = pattern();
  EXPECT_DOUBLE_EQ(ssim_rgb8(k_w, k_h, a, a), 1.0);
  EXPECT_TRUE(std::isinf(psnr_rgb8(a, a)));
  const std::vector<float> f(size_t(k_w) * k_h * 4, 0.25f);
  EXPECT_EQ(rmse_rgb(f, f), 0.0);
  EXPECT_EQ(max_abs_rgb(f, f), 0.0);
}

TEST(ImageMetricsTest, UniformOffsetGivesTextbookFigures) {
  std::vector<uint8_t> a(size_t(k_w) * k_h * 4, 100), b = a;
  for (size_t i = 0; i < b.size(); ++i)
    if (i % 4 != 3) b[i] = 110;  // alpha differs nowhere, and is ignored anyway
  EXPECT_NEAR(psnr_rgb8(a, b), 20.0 * std::log10(255.0 / 10.0), 1e-9);

  std::vector<float> x(size_t(k_w) * k_h * 4, 1.0f), y = x;
  for (size_t i = 0; i < y.size(); ++i) y[i] = i % 4 == 3 ? 100.0f : 1.5f;  // alpha ignored
  y[8] = 4.0f;  // one red value off by 3
  const double n = double(k_w) * k_h * 3;
  EXPECT_NEAR(rmse_rgb(x, y), std::sqrt(((n - 1) * 0.25 + 9.0) / n), 1e-9);
  EXPECT_NEAR(max_abs_rgb(x, y), 3.0, 1e-9);
  EXPECT_NEAR(rms_rgb(x), 1.0, 1e-9);
}

TEST(ImageMetricsTest, NonFiniteValuesAreCountedNotAveraged) {
  std::vector<float> x(4 * 4, 1.0f), y(4 * 4, 2.0f);
  x[1] = std::numeric_limits<float>::infinity();  // pixel 0
  y[6] = std::numeric_limits<float>::quiet_NaN();  // pixel 1
  y[7] = std::numeric_limits<float>::quiet_NaN();  // alpha: ignored
  EXPECT_EQ(count_nonfinite_rgb(x, y), 2u);
  EXPECT_NEAR(rmse_rgb(x, y), 1.0, 1e-12);  // the 10 finite RGB pairs all differ by 1
  EXPECT_NEAR(max_abs_rgb(x, y), 1.0, 1e-12);
  EXPECT_TRUE(std::isfinite(rms_rgb(x)));
}

TEST(ImageMetricsTest, DegradationsLowerSsimInOrderOfStrength) {
  const std::vector<uint8_t> a = pattern();
  const double light = ssim_rgb8(k_w, k_h, a, noisy(a, 4.0, 1));
  const double heavy = ssim_rgb8(k_w, k_h, a, noisy(a, 30.0, 1));
  EXPECT_LT(light, 1.0);
  EXPECT_LT(heavy, light - 0.1);
  EXPECT_GT(heavy, 0.0);
  const double blur = ssim_rgb8(k_w, k_h, a, blurred(a));
  EXPECT_LT(blur, 0.99);
  // Symmetric in its arguments.
  const std::vector<uint8_t> b = noisy(a, 10.0, 2);
  EXPECT_NEAR(ssim_rgb8(k_w, k_h, a, b), ssim_rgb8(k_w, k_h, b, a), 1e-12);
  // Halved contrast around mid grey: same structure, lower SSIM (the contrast term).
  std::vector<uint8_t> flat = a;
  for (size_t i = 0; i < flat.size(); ++i)
    if (i % 4 != 3) flat[i] = uint8_t(128 + (int(a[i]) - 128) / 2);
  EXPECT_LT(ssim_rgb8(k_w, k_h, a, flat), 0.95);
}

TEST(ImageMetricsTest, DifferenceImageAndBadInput) {
  std::vector<uint8_t> a(4 * 4, 10), b = a;
  b[0] = 30;
  const std::vector<uint8_t> d = difference_rgb8(a, b, 4.0);
  EXPECT_EQ(d[0], 80);
  EXPECT_EQ(d[1], 0);
  EXPECT_EQ(d[3], 255);
  EXPECT_EQ(difference_rgb8(a, std::vector<uint8_t>(16, 200), 4.0)[0], 255);  // clamped
  EXPECT_THROW(ssim_rgb8(2, 2, a, b), std::invalid_argument);  // smaller than the window
  EXPECT_THROW(psnr_rgb8(a, std::vector<uint8_t>(8, 0)), std::invalid_argument);
  EXPECT_THROW(ssim_rgb8(k_w, k_h, a, b), std::invalid_argument);  // size mismatch
}

}  // namespace
}  // namespace skyglass::bench
