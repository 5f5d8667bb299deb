#pragma once
// The physical description of a planet's atmosphere (Bruneton & Neyret's model):
// two exponential scattering layers (Rayleigh, Mie), one tent-shaped absorption
// layer (ozone), a Lambertian ground and the sun. SI units throughout (metres,
// m^-1); the GPU side converts to kilometres (shaders/shared/atmosphere_types.h).
#include <array>
#include <optional>

namespace skyglass::atmosphere {

using Rgb = std::array<double, 3>;  ///< values at the three wavelengths (680, 550, 440 nm by default)

/// Wavelengths the three channels are computed at, in nm.
inline constexpr Rgb k_default_wavelengths_nm{680.0, 550.0, 440.0};

struct AtmosphereParameters {
  double bottom_radius_m = 6360e3;  ///< planet surface
  double top_radius_m = 6420e3;     ///< where the density is taken as zero

  Rgb rayleigh_scattering{5.802e-6, 13.558e-6, 33.100e-6};  ///< at the ground, m^-1 (no absorption)
  double rayleigh_scale_height_m = 8000.0;

  Rgb mie_scattering{3.996e-6, 3.996e-6, 3.996e-6};  ///< at the ground, m^-1
  Rgb mie_extinction{4.44e-6, 4.44e-6, 4.44e-6};     ///< scattering + absorption, m^-1
  double mie_scale_height_m = 1200.0;
  double mie_g = 0.8;  ///< Cornette-Shanks asymmetry

  /// Ozone: density 0 at bottom, rising linearly to 1 at peak, back to 0 at top (altitudes).
  Rgb absorption_extinction{0.650e-6, 1.881e-6, 0.085e-6};  ///< at the peak, m^-1
  double absorption_bottom_m = 10e3;
  double absorption_peak_m = 25e3;
  double absorption_top_m = 40e3;

  Rgb ground_albedo{0.1, 0.1, 0.1};
  Rgb solar_irradiance{1.474, 1.8504, 1.91198};  ///< at the top of the atmosphere, W m^-2 nm^-1
  double sun_angular_radius = 0.004675;          ///< rad

  /// Smallest sun cosine the scattering tables cover. Unset: cos(102 deg) with
  /// fp16 tables, cos(120 deg) with fp32 tables (resolved_mu_s_min()).
  std::optional<double> mu_s_min;
};

/// The Earth of Bruneton's 2017 reference demo (the defaults above).
AtmosphereParameters earth();

/// mu_s_min actually used for tables of the given precision.
double resolved_mu_s_min(const AtmosphereParameters& p, bool fp32_tables);

/// Throws std::invalid_argument listing every invalid field by name, with its
/// value and what it must be (all problems at once).
void validate(const AtmosphereParameters& p);

/// Koschmieder: ground-level Mie extinction for a meteorological visibility of
/// `km` (2 % contrast threshold: V = 3.912 / beta_ext), with the Rayleigh part at
/// 550 nm subtracted; Mie scattering keeps the parameters' single-scattering
/// albedo. Throws std::invalid_argument if the visibility is not positive or is
/// longer than what the Rayleigh part alone allows.
AtmosphereParameters with_visibility_km(const AtmosphereParameters& p, double km);

/// Visibility in km (Koschmieder, 2 %) of the ground-level extinction at 550 nm.
double visibility_km(const AtmosphereParameters& p);

}  // namespace skyglass::atmosphere
