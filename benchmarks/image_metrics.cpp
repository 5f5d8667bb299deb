#include "benchmarks/image_metrics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace skyglass::bench {
namespace {

template <typename T>
void check_same(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size() || a.size() % 4 != 0 || a.empty())
    throw std::invalid_argument("image metrics: images of " + std::to_string(a.size()) + " and " +
                                std::to_string(b.size()) + " values (need the same, non-zero RGBA size)");
}

constexpr int k_radius = 5;  // 11x11 window
constexpr double k_sigma = 1.5;

std::array<double, 2 * k_radius + 1> gaussian_window() {
  std::array<double, 2 * k_radius + 1> w{};
  double sum = 0.0;
  for (int i = -k_radius; i <= k_radius; ++i) sum += w[size_t(i + k_radius)] = std::exp(-0.5 * i * i / (k_sigma * k_sigma));
  for (double& v : w) v /= sum;
  return w;
}

// The Gaussian-weighted mean of `img` at every window position fully inside
// the image ("valid" filtering, as the paper's reference implementation does):
// (width - 10) x (height - 10) values. Separable: rows, then columns.
std::vector<double> filter_valid(const std::vector<double>& img, int width, int height) {
  static const auto w = gaussian_window();
  const int ow = width - 2 * k_radius, oh = height - 2 * k_radius;
  std::vector<double> rows(size_t(ow) * size_t(height));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < ow; ++x) {
      double s = 0.0;
      for (int k = 0; k <= 2 * k_radius; ++k) s += w[size_t(k)] * img[size_t(y) * size_t(width) + size_t(x + k)];
      rows[size_t(y) * size_t(ow) + size_t(x)] = s;
    }
  std::vector<double> out(size_t(ow) * size_t(oh));
  for (int y = 0; y < oh; ++y)
    for (int x = 0; x < ow; ++x) {
      double s = 0.0;
      for (int k = 0; k <= 2 * k_radius; ++k) s += w[size_t(k)] * rows[size_t(y + k) * size_t(ow) + size_t(x)];
      out[size_t(y) * size_t(ow) + size_t(x)] = s;
    }
  return out;
}

double ssim_channel(int width, int height, const std::vector<double>& x, const std::vector<double>& y) {
  constexpr double L = 255.0, c1 = (0.01 * L) * (0.01 * L), c2 = (0.03 * L) * (0.03 * L);
  std::vector<double> xx(x.size()), yy(x.size()), xy(x.size());
  for (size_t i = 0; i < x.size(); ++i) xx[i] = x[i] * x[i], yy[i] = y[i] * y[i], xy[i] = x[i] * y[i];
  const std::vector<double> mx = filter_valid(x, width, height), my = filter_valid(y, width, height);
  const std::vector<double> sxx = filter_valid(xx, width, height), syy = filter_valid(yy, width, height),
                            sxy = filter_valid(xy, width, height);
  double sum = 0.0;
  for (size_t i = 0; i < mx.size(); ++i) {
    const double vx = sxx[i] - mx[i] * mx[i], vy = syy[i] - my[i] * my[i], cxy = sxy[i] - mx[i] * my[i];
    sum += ((2.0 * mx[i] * my[i] + c1) * (2.0 * cxy + c2)) /
           ((mx[i] * mx[i] + my[i] * my[i] + c1) * (vx + vy + c2));
  }
  return sum / double(mx.size());
}

}  // namespace

double rmse_rgb(const std::vector<float>& a, const std::vector<float>& b) {
  check_same(a, b);
  double sq = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < a.size(); ++i)
    if (i % 4 != 3 && std::isfinite(a[i]) && std::isfinite(b[i])) {
      const double d = double(a[i]) - double(b[i]);
      sq += d * d;
      ++n;
    }
  return n ? std::sqrt(sq / double(n)) : 0.0;
}

double max_abs_rgb(const std::vector<float>& a, const std::vector<float>& b) {
  check_same(a, b);
  double mx = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
    if (i % 4 != 3 && std::isfinite(a[i]) && std::isfinite(b[i])) mx = std::max(mx, std::abs(double(a[i]) - double(b[i])));
  return mx;
}

uint64_t count_nonfinite_rgb(const std::vector<float>& a, const std::vector<float>& b) {
  check_same(a, b);
  uint64_t count = 0;
  for (size_t p = 0; p < a.size(); p += 4) {
    bool bad = false;
    for (size_t c = 0; c < 3; ++c) bad = bad || !std::isfinite(a[p + c]) || !std::isfinite(b[p + c]);
    count += bad ? 1 : 0;
  }
  return count;
}

double rms_rgb(const std::vector<float>& a) {
  return rmse_rgb(a, std::vector<float>(a.size(), 0.0f));
}

double psnr_rgb8(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  check_same(a, b);
  double sq = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
    if (i % 4 != 3) {
      const double d = double(a[i]) - double(b[i]);
      sq += d * d;
    }
  const double mse = sq / double(a.size() / 4 * 3);
  if (mse == 0.0) return std::numeric_limits<double>::infinity();
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

double ssim_rgb8(uint32_t width, uint32_t height, const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  check_same(a, b);
  if (size_t(width) * height * 4 != a.size())
    throw std::invalid_argument("ssim: " + std::to_string(width) + "x" + std::to_string(height) +
                                " does not match the image size");
  if (width < 2 * k_radius + 1 || height < 2 * k_radius + 1)
    throw std::invalid_argument("ssim: images must be at least 11x11 pixels (the window), not " +
                                std::to_string(width) + "x" + std::to_string(height));
  double sum = 0.0;
  for (int c = 0; c < 3; ++c) {
    std::vector<double> x(size_t(width) * height), y(x.size());
    for (size_t i = 0; i < x.size(); ++i) x[i] = a[4 * i + size_t(c)], y[i] = b[4 * i + size_t(c)];
    sum += ssim_channel(int(width), int(height), x, y);
  }
  return sum / 3.0;
}

std::vector<uint8_t> difference_rgb8(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, double gain) {
  check_same(a, b);
  std::vector<uint8_t> out(a.size());
  for (size_t i = 0; i < a.size(); ++i)
    out[i] = i % 4 == 3 ? 255
                        : uint8_t(std::min(255.0, std::round(std::abs(double(a[i]) - double(b[i])) * gain)));
  return out;
}

}  // namespace skyglass::bench
