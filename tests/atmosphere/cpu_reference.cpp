#include "tests/atmosphere/cpu_reference.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace skyglass::test {
namespace {

constexpr double k_pi = std::numbers::pi;
// 8-point Gauss-Legendre on [-1, 1].
constexpr double k_gl_x[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                              0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
constexpr double k_gl_w[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                              0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

template <class F>
void for_each_node(double a, double b, int panels, F&& f) {  // f(s, weight)
  const double h = (b - a) / panels;
  for (int p = 0; p < panels; ++p) {
    const double c = a + (p + 0.5) * h;
    for (int i = 0; i < 8; ++i) f(c + 0.5 * h * k_gl_x[i], 0.5 * h * k_gl_w[i]);
  }
}

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

}  // namespace

ReferenceAtmosphere::ReferenceAtmosphere(const atmosphere::AtmosphereParameters& p, double mu_s_min)
    : bottom_(p.bottom_radius_m / 1000.0), top_(p.top_radius_m / 1000.0), mu_s_min_(mu_s_min), p_(p) {}

bool ReferenceAtmosphere::hits_ground(double r, double mu) const {
  return mu < 0 && r * r * (mu * mu - 1) + bottom_ * bottom_ >= 0;
}
double ReferenceAtmosphere::horizon_mu(double r) const {
  return -std::sqrt(std::max(1 - (bottom_ / r) * (bottom_ / r), 0.0));
}
double ReferenceAtmosphere::distance_to_top(double r, double mu) const {
  return std::max(-r * mu + std::sqrt(std::max(r * r * (mu * mu - 1) + top_ * top_, 0.0)), 0.0);
}
double ReferenceAtmosphere::distance_to_bottom(double r, double mu) const {
  return std::max(-r * mu - std::sqrt(std::max(r * r * (mu * mu - 1) + bottom_ * bottom_, 0.0)), 0.0);
}

double ReferenceAtmosphere::rayleigh_density(double h) const {
  return std::exp(-h * 1000.0 / p_.rayleigh_scale_height_m);
}
double ReferenceAtmosphere::mie_density(double h) const { return std::exp(-h * 1000.0 / p_.mie_scale_height_m); }

Spectrum ReferenceAtmosphere::extinction(double h) const {
  const double hm = h * 1000.0;
  double ozone = 0;
  if (hm > p_.absorption_bottom_m && hm < p_.absorption_top_m)
    ozone = hm < p_.absorption_peak_m ? (hm - p_.absorption_bottom_m) / (p_.absorption_peak_m - p_.absorption_bottom_m)
                                      : (p_.absorption_top_m - hm) / (p_.absorption_top_m - p_.absorption_peak_m);
  Spectrum e;
  for (int c = 0; c < 3; ++c)
    e.v[c] = 1000.0 * (p_.rayleigh_scattering[c] * rayleigh_density(h) + p_.mie_extinction[c] * mie_density(h) +
                       p_.absorption_extinction[c] * ozone);
  return e;
}

Spectrum ReferenceAtmosphere::optical_depth(double r, double mu, double d, int panels) const {
  Spectrum od;
  for_each_node(0.0, d, panels, [&](double s, double w) {
    const double h = std::sqrt(s * s + 2 * r * mu * s + r * r) - bottom_;
    const Spectrum e = extinction(std::max(h, 0.0));
    for (int c = 0; c < 3; ++c) od.v[c] += w * e.v[c];
  });
  return od;
}

Spectrum ReferenceAtmosphere::optical_depth_to_top(double r, double mu, int panels) const {
  return optical_depth(r, mu, distance_to_top(r, mu), panels);
}

double ReferenceAtmosphere::sun_visibility(double r, double mu_s) const {
  const double sin_h = bottom_ / r, cos_h = -std::sqrt(std::max(1 - sin_h * sin_h, 0.0));
  const double a = p_.sun_angular_radius;
  return smoothstep(-sin_h * a, sin_h * a, mu_s - cos_h);
}

Spectrum ReferenceAtmosphere::transmittance_to_sun(double r, double mu_s) const {
  Spectrum t;
  const double vis = sun_visibility(r, mu_s);
  if (vis <= 0) return t;
  // Within the fade the sun is partly below the horizon: its light grazes the horizon.
  const Spectrum od = optical_depth_to_top(r, std::max(mu_s, horizon_mu(r)), 16);
  for (int c = 0; c < 3; ++c) t.v[c] = vis * std::exp(-od.v[c]);
  return t;
}

void ReferenceAtmosphere::single_scattering(double r, double mu, double mu_s, double nu, bool ground,
                                            Spectrum& rayleigh, Spectrum& mie, int panels) const {
  rayleigh = {};
  mie = {};
  const double end = ground ? distance_to_bottom(r, mu) : distance_to_top(r, mu);
  // Cumulative optical depth from the origin: each gap between nodes gets its own small quadrature.
  Spectrum od;
  double previous = 0;
  for_each_node(0.0, end, panels, [&](double s, double w) {
    const Spectrum gap = [&] {
      Spectrum g;
      const double len = s - previous;
      for (int i = 0; i < 8; ++i) {
        const double x = previous + 0.5 * len * (1 + k_gl_x[i]);
        const double h = std::sqrt(x * x + 2 * r * mu * x + r * r) - bottom_;
        const Spectrum e = extinction(std::max(h, 0.0));
        for (int c = 0; c < 3; ++c) g.v[c] += 0.5 * len * k_gl_w[i] * e.v[c];
      }
      return g;
    }();
    for (int c = 0; c < 3; ++c) od.v[c] += gap.v[c];
    previous = s;
    const double r_s = std::sqrt(s * s + 2 * r * mu * s + r * r);
    const double h = std::max(r_s - bottom_, 0.0);
    const double mu_s_s = std::clamp((r * mu_s + s * nu) / r_s, -1.0, 1.0);
    const Spectrum sun = transmittance_to_sun(r_s, mu_s_s);
    for (int c = 0; c < 3; ++c) {
      const double t = std::exp(-od.v[c]) * sun.v[c] * w * p_.solar_irradiance[c] * 1000.0;
      rayleigh.v[c] += t * p_.rayleigh_scattering[c] * rayleigh_density(h);
      mie.v[c] += t * p_.mie_scattering[c] * mie_density(h);
    }
  });
}

double ReferenceAtmosphere::rayleigh_phase(double nu) { return 3.0 / (16.0 * k_pi) * (1 + nu * nu); }
double ReferenceAtmosphere::mie_phase(double nu) const {
  const double g = p_.mie_g;
  return 3.0 / (8.0 * k_pi) * (1 - g * g) / (2 + g * g) * (1 + nu * nu) / std::pow(1 + g * g - 2 * g * nu, 1.5);
}

Spectrum ReferenceAtmosphere::order1_radiance(double r, double mu, double mu_s, double nu, int panels) const {
  const bool ground = hits_ground(r, mu);
  Spectrum ray, mie, out;
  single_scattering(r, mu, mu_s, nu, ground, ray, mie, panels);
  for (int c = 0; c < 3; ++c) out.v[c] = ray.v[c] * rayleigh_phase(nu) + mie.v[c] * mie_phase(nu);
  if (ground) {  // the sunlit ground seen along the ray (first bounce)
    const double d = distance_to_bottom(r, mu);
    const Spectrum od = optical_depth(r, mu, d, panels / 2);
    const double mu_s_g = std::clamp((r * mu_s + d * nu) / bottom_, -1.0, 1.0);
    const Spectrum sun = transmittance_to_sun(bottom_, mu_s_g);
    for (int c = 0; c < 3; ++c)
      out.v[c] += std::exp(-od.v[c]) * p_.ground_albedo[c] / k_pi * p_.solar_irradiance[c] * sun.v[c] *
                  std::max(mu_s_g, 0.0);
  }
  return out;
}

Spectrum ReferenceAtmosphere::order2_radiance(double r, double mu, double mu_s, double nu, int ray_nodes, int theta,
                                              int phi) const {
  // Frame: z up at the origin, view ray in the xz plane, sun from (mu_s, nu).
  const double sin_mu = std::sqrt(std::max(1 - mu * mu, 0.0));
  const Vec3d view{sin_mu, 0, mu};
  const double sin_s = std::sqrt(std::max(1 - mu_s * mu_s, 0.0));
  const double sx = sin_mu > 1e-9 ? (nu - mu * mu_s) / sin_mu : 0.0;
  const Vec3d sun{sx, std::sqrt(std::max(sin_s * sin_s - sx * sx, 0.0)), mu_s};
  const bool ground = hits_ground(r, mu);
  const double end = ground ? distance_to_bottom(r, mu) : distance_to_top(r, mu);
  Spectrum out;
  for_each_node(0.0, end, ray_nodes, [&](double s, double w) {
    const Vec3d x{s * view[0], 0, r + s * view[2]};
    const double r_x = std::sqrt(x[0] * x[0] + x[2] * x[2]);
    const Vec3d up{x[0] / r_x, 0, x[2] / r_x};
    const double h = std::max(r_x - bottom_, 0.0);
    const double mu_s_x = sun[0] * up[0] + sun[2] * up[2];
    const Spectrum t = [&] {
      const Spectrum od = optical_depth(r, mu, s, 16);
      Spectrum tt;
      for (int c = 0; c < 3; ++c) tt.v[c] = std::exp(-od.v[c]);
      return tt;
    }();
    // Incoming directions: a theta x phi grid around the view direction, so the Mie
    // lobe towards the viewer is resolved (theta nodes are Gauss-Legendre in cos).
    Spectrum j;
    for_each_node(-1.0, 1.0, theta / 8, [&](double c_t, double w_t) {
      const double s_t = std::sqrt(std::max(1 - c_t * c_t, 0.0));
      for (int m = 0; m < phi; ++m) {
        const double ph = (m + 0.5) * 2 * k_pi / phi;
        // Basis around the view: view, e1 = (0, 1, 0), e2 = view x e1.
        const Vec3d e2{-view[2], 0, view[0]};
        const Vec3d wi{c_t * view[0] + s_t * std::sin(ph) * e2[0], s_t * std::cos(ph),
                       c_t * view[2] + s_t * std::sin(ph) * e2[2]};
        const double mu_i = wi[0] * up[0] + wi[2] * up[2];
        const double nu_i = wi[0] * sun[0] + wi[1] * sun[1] + wi[2] * sun[2];
        const Spectrum l = order1_radiance(r_x, std::clamp(mu_i, -1.0, 1.0), mu_s_x, nu_i, 8);
        // Light arriving from wi scatters into -view... towards the viewer: angle between
        // the propagation direction (-wi) and the outgoing direction (-view) is c_t.
        const double dw = w_t * 2 * k_pi / phi;
        for (int c = 0; c < 3; ++c)
          j.v[c] += dw * l.v[c] *
                    1000.0 * (p_.rayleigh_scattering[c] * rayleigh_density(h) * rayleigh_phase(c_t) +
                              p_.mie_scattering[c] * mie_density(h) * mie_phase(c_t));
      }
    });
    for (int c = 0; c < 3; ++c) out.v[c] += w * t.v[c] * j.v[c];
  });
  return out;
}

}  // namespace skyglass::test
