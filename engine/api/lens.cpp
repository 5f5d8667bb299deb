#include "engine/api/lens.hpp"

#include "skyglass/error.hpp"

#include <algorithm>
#include <cmath>

namespace skyglass::api {
namespace {

double kb_theta_d(const Distortion& d, double theta) {
  const double t2 = theta * theta;
  return theta * (1.0 + t2 * (d.k1 + t2 * (d.k2 + t2 * (d.k3 + t2 * d.k4))));
}

}  // namespace

glm::dvec2 distort(const Distortion& d, glm::dvec2 p) {
  switch (d.model) {
    case LensModel::Pinhole:
      return p;
    case LensModel::BrownConrady: {
      const double r2 = p.x * p.x + p.y * p.y;
      const double radial = 1.0 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
      return {p.x * radial + 2.0 * d.p1 * p.x * p.y + d.p2 * (r2 + 2.0 * p.x * p.x),
              p.y * radial + d.p1 * (r2 + 2.0 * p.y * p.y) + 2.0 * d.p2 * p.x * p.y};
    }
    case LensModel::KannalaBrandt: {
      const double r = std::sqrt(p.x * p.x + p.y * p.y);
      if (r < 1e-12) return p;
      return p * (kb_theta_d(d, std::atan(r)) / r);
    }
  }
  return p;
}

std::optional<glm::dvec2> undistort(const Distortion& d, glm::dvec2 q) {
  const double max_r = std::tan(k_max_ray_angle_rad);
  if (d.model == LensModel::Pinhole) {
    if (glm::length(q) > max_r) return std::nullopt;
    return q;
  }
  if (d.model == LensModel::KannalaBrandt) {
    // Solve theta_d(theta) = |q| by Newton from theta = |q|; theta_d must rise.
    const double rd = glm::length(q);
    if (rd < 1e-12) return q;
    double theta = std::min(rd, k_max_ray_angle_rad);
    for (int i = 0; i < 50; ++i) {
      const double t2 = theta * theta;
      const double slope = 1.0 + t2 * (3.0 * d.k1 + t2 * (5.0 * d.k2 + t2 * (7.0 * d.k3 + t2 * 9.0 * d.k4)));
      if (slope <= 0.0) return std::nullopt;
      const double step = (kb_theta_d(d, theta) - rd) / slope;
      theta -= step;
      if (std::abs(step) < 1e-14) break;
    }
    if (!(theta >= 0.0 && theta <= k_max_ray_angle_rad)) return std::nullopt;
    if (std::abs(kb_theta_d(d, theta) - rd) > 1e-10) return std::nullopt;
    return q * (std::tan(theta) / rd);
  }
  // Brown-Conrady: Newton in 2D with the analytic Jacobian, from p = q.
  glm::dvec2 p = q;
  for (int i = 0; i < 100; ++i) {
    const glm::dvec2 f = distort(d, p) - q;
    if (glm::length(f) < 1e-14) break;
    const double x = p.x, y = p.y, r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
    const double dradial = 2.0 * (d.k1 + r2 * (2.0 * d.k2 + r2 * 3.0 * d.k3));  // d radial / d (r2) * 2
    const double jxx = radial + x * x * dradial + 2.0 * d.p1 * y + 6.0 * d.p2 * x;
    const double jxy = x * y * dradial + 2.0 * d.p1 * x + 2.0 * d.p2 * y;
    const double jyx = x * y * dradial + 2.0 * d.p1 * x + 2.0 * d.p2 * y;
    const double jyy = radial + y * y * dradial + 6.0 * d.p1 * y + 2.0 * d.p2 * x;
    const double det = jxx * jyy - jxy * jyx;
    if (!(std::abs(det) > 1e-12)) return std::nullopt;
    p -= glm::dvec2(jyy * f.x - jxy * f.y, -jyx * f.x + jxx * f.y) / det;
    if (!(glm::length(p) < 1e6)) return std::nullopt;
  }
  if (glm::length(distort(d, p) - q) > 1e-10 || glm::length(p) > max_r) return std::nullopt;
  // A fold (the radial factor turning back) maps two rays to one pixel: only the
  // inner one, where the model still grows outwards, is the lens's.
  const double r2 = glm::dot(p, p);
  const double radial = 1.0 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
  const double dradial = 2.0 * (d.k1 + r2 * (2.0 * d.k2 + r2 * 3.0 * d.k3));
  if (radial + r2 * dradial <= 0.0 || radial <= 0.0) return std::nullopt;
  return p;
}

LensWarp make_lens_warp(const Intrinsics& k, const Distortion& d, uint32_t width, uint32_t height) {
  std::vector<glm::dvec2> rays(size_t(width) * height);
  std::vector<bool> valid(rays.size(), false);
  glm::dvec2 lo(1e30), hi(-1e30);
  for (uint32_t v = 0; v < height; ++v)
    for (uint32_t u = 0; u < width; ++u) {
      const size_t i = size_t(v) * width + u;
      const std::optional<glm::dvec2> p = undistort(d, {(u - k.cx) / k.fx, (v - k.cy) / k.fy});
      if (!p) continue;
      rays[i] = *p;
      valid[i] = true;
      lo = glm::min(lo, *p);
      hi = glm::max(hi, *p);
    }
  if (lo.x > hi.x)
    throw Error(ErrorCode::InvalidRequest,
                "FrameRequest.distortion: no output pixel sees through this lens model; "
                "check the coefficients' signs and size");
  // Keep the output's focal lengths (same detail at the centre) unless the
  // wide view would exceed twice the output size; 1 px margin each side for
  // the bilinear footprint.
  const double scale =
      std::min({1.0, 2.0 * width / ((hi.x - lo.x) * k.fx + 3.0), 2.0 * height / ((hi.y - lo.y) * k.fy + 3.0)});
  LensWarp w;
  w.source.fx = k.fx * scale;
  w.source.fy = k.fy * scale;
  w.source_width = uint32_t(std::ceil((hi.x - lo.x) * w.source.fx)) + 3;
  w.source_height = uint32_t(std::ceil((hi.y - lo.y) * w.source.fy)) + 3;
  w.source.cx = 1.0 - lo.x * w.source.fx;
  w.source.cy = 1.0 - lo.y * w.source.fy;
  auto map = std::make_shared<std::vector<glm::vec2>>(rays.size(), glm::vec2(-1.0f));
  for (size_t i = 0; i < rays.size(); ++i)
    if (valid[i])
      (*map)[i] = glm::vec2(float(w.source.fx * rays[i].x + w.source.cx), float(w.source.fy * rays[i].y + w.source.cy));
  w.map = std::move(map);
  return w;
}

}  // namespace skyglass::api

namespace skyglass {

std::optional<std::array<double, 2>> project_point(const Intrinsics& k, const Distortion& d, const Vec3& c) {
  if (!(c[2] > 0.0)) return std::nullopt;
  const glm::dvec2 q = api::distort(d, {c[0] / c[2], c[1] / c[2]});
  return std::array<double, 2>{k.fx * q.x + k.cx, k.fy * q.y + k.cy};
}

}  // namespace skyglass
