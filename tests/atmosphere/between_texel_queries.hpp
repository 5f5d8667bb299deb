#pragma once
// The random (r, mu, mu_s, nu) at which the single-scattering test reads the tables
// between texels, shared with the interpolation probe so that both read the same
// points.
#include "tests/atmosphere/cpu_reference.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace skyglass::test {

struct ScatteringQuery {
  double r, mu, mu_s, nu;
  bool ground;
};

/// The "near the horizon": the view direction within 2 degrees of it.
inline bool near_horizon(const ReferenceAtmosphere& ref, const ScatteringQuery& q) {
  return std::abs(std::acos(std::clamp(q.mu, -1.0, 1.0)) - std::acos(ref.horizon_mu(q.r))) < 2.0 * M_PI / 180.0;
}

/// `count` draws (seed 7): altitude quadratic towards the ground up to 60 km, a
/// third of the view directions within 0.03 of the horizon's mu, the sun anywhere
/// above mu_s_min, nu any geometrically possible value. Rounded to float, as the
/// GPU receives them.
inline std::vector<ScatteringQuery> between_texel_queries(const ReferenceAtmosphere& ref, int count = 1500) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<ScatteringQuery> out;
  for (int i = 0; i < count; ++i) {
    ScatteringQuery q;
    q.r = ref.bottom() + 60.0 * std::pow(u(rng), 2.0);
    q.mu = i % 3 == 0 ? std::clamp(ref.horizon_mu(q.r) + 0.06 * (u(rng) - 0.5), -1.0, 1.0) : 2 * u(rng) - 1;
    q.mu_s = ref.mu_s_min() + (1 - ref.mu_s_min()) * u(rng);
    const double spread = std::sqrt((1 - q.mu * q.mu) * (1 - q.mu_s * q.mu_s));
    q.nu = q.mu * q.mu_s + spread * (2 * u(rng) - 1);
    q.r = double(float(q.r)), q.mu = double(float(q.mu)), q.mu_s = double(float(q.mu_s)), q.nu = double(float(q.nu));
    q.ground = ref.hits_ground(q.r, q.mu);
    out.push_back(q);
  }
  return out;
}

}  // namespace skyglass::test
