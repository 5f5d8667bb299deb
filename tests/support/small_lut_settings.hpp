#pragma once
// The smallest atmosphere tables the tests use: 8 r x 32 mu x 8 mu_s x 4 nu
// scattering, 64 x 16 transmittance, 16 x 8 irradiance, 8 x 16 density
// directions, 100 single-scattering segments. For tests about behaviour (caching,
// wiring, goldens), not accuracy.
#include "engine/atmosphere/lut_settings.hpp"

#include <cstdint>

namespace skyglass::test {

inline atmosphere::LutSettings small_lut_settings(uint32_t orders, bool fp32_scattering = false) {
  atmosphere::LutSettings s;
  s.transmittance_width = 64;
  s.transmittance_height = 16;
  s.irradiance_width = 16;
  s.irradiance_height = 8;
  s.scattering = {8, 32, 8, 4};
  s.density_directions = 8;
  // The default before it went to 300 for accuracy at default sizes: tests of
  // behaviour keep their cost, and the goldens the integration they were made with.
  s.single_segments = 100;
  s.orders = orders;
  s.fp32_scattering = fp32_scattering;
  return s;
}

}  // namespace skyglass::test
