#pragma once
// Cache keys of the precomputation nodes: each key hashes exactly the parameter
// groups and knobs its node's output depends on, so that changing, say, the
// ground albedo reruns only the multiple-scattering nodes (transmittance, direct
// irradiance and single scattering keep their keys and are skipped).
#include "engine/atmosphere/atmosphere_parameters.hpp"
#include "engine/atmosphere/lut_settings.hpp"

#include <cstdint>

namespace skyglass::atmosphere {

/// 64-bit FNV-1a over values; -0.0 and +0.0 hash alike.
class Hasher {
 public:
  Hasher& add(uint64_t v);
  Hasher& add(double v);
  Hasher& add(const Rgb& v);
  uint64_t value() const { return h_; }

 private:
  uint64_t h_ = 0xcbf29ce484222325ull;
};

struct CacheKeys {
  uint64_t transmittance = 0;      ///< radii, extinction profiles, table size
  uint64_t direct_irradiance = 0;  ///< + solar irradiance, sun radius, irradiance size
  uint64_t single_scattering = 0;  ///< + scattering coefficients, mu_s_min, table size/format, wavelengths
  /// Orders >= 2 (density, indirect irradiance, multiple scattering) add the
  /// order index to this: + Mie g, ground albedo, density grid/directions, and the
  /// order policy (fixed N, or adaptive with its epsilon).
  uint64_t multiple_base = 0;
  uint64_t for_order(uint64_t base, uint32_t order, uint32_t step) const;
  friend bool operator==(const CacheKeys&, const CacheKeys&) = default;
};

CacheKeys cache_keys(const AtmosphereParameters& p, const LutSettings& s);

}  // namespace skyglass::atmosphere
