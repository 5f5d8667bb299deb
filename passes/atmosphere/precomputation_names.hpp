#pragma once
// The names one Bruneton precomputation's persistent tables and cached passes
// go by across frames and processes: the graph declares them, the executor's
// pool keeps tables and cache keys under them from frame to frame, and the LUT
// disk cache stores them (lut_cache.hpp). Every node and AtmosphereLuts's cache
// stages take them from here, so each is spelled once and a stage cannot name a
// table or pass the graph lacks.
//
// A precomputation is "atmosphere" (3 wavelengths), or "atmosphere.band<b>" for
// each band of three wavelengths when more are sampled; then the spectral
// projection writes the renderer's tables under the "atmosphere" names.
#include "rendergraph/persistent_id.hpp"

#include <cstdint>
#include <string>
#include <utility>

namespace skyglass::passes::atmosphere {

class PrecomputationNames {
 public:
  /// The whole-spectrum precomputation ("atmosphere").
  PrecomputationNames() = default;
  /// Band `b` of a multi-wavelength precomputation ("atmosphere.band<b>").
  static PrecomputationNames band(uint32_t b) { return PrecomputationNames("atmosphere.band" + std::to_string(b)); }

  const std::string& prefix() const { return prefix_; }

  // Persistent tables.
  rg::PersistentId transmittance() const { return rg::PersistentId(prefix_ + ".transmittance"); }
  rg::PersistentId direct_irradiance() const { return rg::PersistentId(prefix_ + ".direct_irradiance"); }
  rg::PersistentId single_rayleigh() const { return rg::PersistentId(prefix_ + ".single_rayleigh"); }
  rg::PersistentId single_mie() const { return rg::PersistentId(prefix_ + ".single_mie"); }
  rg::PersistentId scattering_density() const { return rg::PersistentId(prefix_ + ".scattering_density"); }
  rg::PersistentId delta_irradiance() const { return rg::PersistentId(prefix_ + ".delta_irradiance"); }
  rg::PersistentId delta_multiple() const { return rg::PersistentId(prefix_ + ".delta_multiple"); }
  rg::PersistentId scattering() const { return rg::PersistentId(prefix_ + ".scattering"); }
  rg::PersistentId irradiance() const { return rg::PersistentId(prefix_ + ".irradiance"); }

  // Cached passes (order k >= 2 for the per-order steps).
  rg::PersistentId transmittance_pass() const { return rg::PersistentId(prefix_ + ".transmittance"); }
  rg::PersistentId direct_irradiance_pass() const { return rg::PersistentId(prefix_ + ".direct_irradiance"); }
  rg::PersistentId single_scattering_pass() const { return rg::PersistentId(prefix_ + ".single_scattering"); }
  /// One order only.
  rg::PersistentId irradiance_zero_pass() const { return rg::PersistentId(prefix_ + ".irradiance_zero"); }
  rg::PersistentId scattering_density_pass(uint32_t k) const {
    return rg::PersistentId(prefix_ + ".scattering_density." + std::to_string(k));
  }
  rg::PersistentId indirect_irradiance_pass(uint32_t k) const {
    return rg::PersistentId(prefix_ + ".indirect_irradiance." + std::to_string(k));
  }
  rg::PersistentId multiple_scattering_pass(uint32_t k) const {
    return rg::PersistentId(prefix_ + ".multiple_scattering." + std::to_string(k));
  }

  // Cache stages (lut_cache.hpp): single scattering, and the orders >= 2.
  std::string base_stage() const { return prefix_ + ".base"; }
  std::string multiple_stage() const { return prefix_ + ".multiple"; }

 private:
  explicit PrecomputationNames(std::string prefix) : prefix_(std::move(prefix)) {}
  std::string prefix_ = "atmosphere";
};

/// The spectral projection's names (multi-wavelength precomputations): its
/// running sums, its pass per band and its cache stage. Its outputs are the
/// whole-spectrum tables (PrecomputationNames{}.scattering(), ...).
struct ProjectionNames {
  static rg::PersistentId sum_scattering() { return rg::PersistentId("atmosphere.spectral_sum.scattering"); }
  static rg::PersistentId sum_single_mie() { return rg::PersistentId("atmosphere.spectral_sum.single_mie"); }
  static rg::PersistentId pass(uint32_t band) {
    return rg::PersistentId("atmosphere.spectral_projection." + std::to_string(band));
  }
  static std::string stage() { return "atmosphere.projection"; }
  /// The stage of the bands' shared transmittance table.
  static std::string transmittance_stage() { return "atmosphere.transmittance"; }
};

}  // namespace skyglass::passes::atmosphere
