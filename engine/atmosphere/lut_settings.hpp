#pragma once
// Knobs of the precomputation: table sizes, number of scattering orders, table
// precision and the cost/accuracy trade-offs of the scattering-density step.
#include <cstdint>
#include <string>

namespace skyglass::atmosphere {

/// 4D scattering table size, packed into a 3D texture of
/// (nu * mu_s) x mu x r texels. mu must be even (one half per ray family).
struct ScatteringSize {
  uint32_t r = 32, mu = 128, mu_s = 32, nu = 8;
  friend bool operator==(const ScatteringSize&, const ScatteringSize&) = default;
};

struct LutSettings {
  uint32_t transmittance_width = 256;  ///< mu axis
  uint32_t transmittance_height = 64;  ///< r axis
  uint32_t irradiance_width = 64;      ///< mu_s axis
  uint32_t irradiance_height = 16;     ///< r axis
  ScatteringSize scattering;
  /// Grid the scattering density J is computed on (before it is integrated along
  /// rays). Zero in a field means "same as `scattering`". J is smooth, so a coarser
  /// grid is the main speed knob (its measured error: docs/atmosphere-luts.md).
  ScatteringSize density{0, 0, 0, 0};
  /// Directions of the density's sphere integral: theta samples (phi gets twice as many).
  uint32_t density_directions = 16;
  /// Integration segments along each table ray: single scattering (log-linear rule,
  /// crowded towards the ray's lowest point) and multiple scattering (trapezoid).
  /// 300 single: with 100, long ground rays of high viewers with a low sun (the
  /// earth's shadow crosses their last, hazy km) read single Mie up to 3.2 % off
  /// at texel centres; 200 read 1.1 %, 300 keeps every texel centre within 1 % /
  /// 2 % with the sun up (single_scattering_test.cpp). The step's cost is linear
  /// in it (measured in docs/RESULTS.md).
  uint32_t single_segments = 300;
  uint32_t multiple_segments = 50;
  /// Scattering orders (1 = single scattering only). Ignored when adaptive.
  uint32_t orders = 4;
  /// Adaptive orders: keep adding orders until the largest relative contribution
  /// of the last order over all texels is below `epsilon` (at most max_orders).
  bool adaptive = false;
  double epsilon = 0.01;
  uint32_t max_orders = 16;
  /// Scattering and single-Mie tables in RGBA32F (otherwise RGBA16F). Transmittance
  /// and irradiance are always RGBA32F.
  bool fp32_scattering = false;
  /// Wavelengths the precomputation samples: 3 = the channels' own (680, 550,
  /// 440 nm); 6..30 (multiples of 3) = evenly over 400-700 nm, precomputed in bands
  /// of three and projected onto the channels keeping luminance and chromaticity
  /// (engine/atmosphere/spectrum.hpp). Costs one precomputation per band.
  uint32_t wavelengths = 3;

  /// The documented fast setting (about a tenth of the reference implementation's
  /// order-4 time): default table sizes and 4 orders, a density grid of half the r
  /// and mu resolution, half the single- and 30 % fewer multiple-scattering
  /// segments per ray. Its measured cost and error against the defaults are in
  /// docs/atmosphere-luts.md.
  static LutSettings fast();
};

/// `density` with zero fields filled from `scattering`.
ScatteringSize resolved_density_size(const LutSettings& s);

/// Throws std::invalid_argument listing every invalid knob by name.
void validate(const LutSettings& s);

/// Bytes of the persistent tables: the outputs the renderer reads.
uint64_t output_bytes(const LutSettings& s);
/// Bytes of the persistent intermediate tables (deltas, density) kept for caching.
uint64_t intermediate_bytes(const LutSettings& s);

/// One line describing the settings, for benchmark tables and logs.
std::string describe(const LutSettings& s);

}  // namespace skyglass::atmosphere
