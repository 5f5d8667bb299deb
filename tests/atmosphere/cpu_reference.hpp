#pragma once
// Independent double-precision reference integrators of the atmosphere model
// (not the shader code): composite Gauss-Legendre quadrature along rays,
// cumulative optical depth along the view ray, and a brute-force second order.
// Units: km and km^-1, planet-centred; the sun is a disc whose visible fraction
// fades smoothly across the horizon exactly as the model defines it.
#include "engine/atmosphere/atmosphere_parameters.hpp"

#include <array>

namespace skyglass::test {

using Vec3d = std::array<double, 3>;

struct Spectrum {
  double v[3] = {0, 0, 0};
};

class ReferenceAtmosphere {
 public:
  explicit ReferenceAtmosphere(const atmosphere::AtmosphereParameters& p, double mu_s_min);

  double bottom() const { return bottom_; }
  double top() const { return top_; }
  double mu_s_min() const { return mu_s_min_; }
  bool hits_ground(double r, double mu) const;
  /// Cosine of the view zenith angle of the horizon seen from radius r (<= 0).
  double horizon_mu(double r) const;
  double distance_to_top(double r, double mu) const;
  double distance_to_bottom(double r, double mu) const;

  /// Optical depth of the segment [0, d] from radius r along mu.
  Spectrum optical_depth(double r, double mu, double d, int panels = 64) const;
  /// Optical depth to the top (sky rays).
  Spectrum optical_depth_to_top(double r, double mu, int panels = 64) const;
  /// Transmittance to the sun from radius r (disc fraction above the horizon included).
  Spectrum transmittance_to_sun(double r, double mu_s) const;

  /// Single scattering without phase functions, as stored in the tables.
  void single_scattering(double r, double mu, double mu_s, double nu, bool ground, Spectrum& rayleigh,
                         Spectrum& mie, int panels = 64) const;
  /// Radiance of order 1 with phases and the first ground bounce (direct sun on the ground).
  Spectrum order1_radiance(double r, double mu, double mu_s, double nu, int panels) const;
  /// Brute-force radiance of order 2 (in-air part only: what the multiple-scattering
  /// delta of order 2 holds): sphere integral of order-1 radiance at each point of the ray.
  Spectrum order2_radiance(double r, double mu, double mu_s, double nu, int ray_nodes, int theta, int phi) const;

  static double rayleigh_phase(double nu);
  double mie_phase(double nu) const;

 private:
  Spectrum extinction(double altitude) const;
  double rayleigh_density(double altitude) const;
  double mie_density(double altitude) const;
  double sun_visibility(double r, double mu_s) const;
  double bottom_, top_, mu_s_min_;
  atmosphere::AtmosphereParameters p_;
};

}  // namespace skyglass::test
