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
  std::string transmittance() const { return prefix_ + ".transmittance"; }
  std::string direct_irradiance() const { return prefix_ + ".direct_irradiance"; }
  std::string single_rayleigh() const { return prefix_ + ".single_rayleigh"; }
  std::string single_mie() const { return prefix_ + ".single_mie"; }
  std::string scattering_density() const { return prefix_ + ".scattering_density"; }
  std::string delta_irradiance() const { return prefix_ + ".delta_irradiance"; }
  std::string delta_multiple() const { return prefix_ + ".delta_multiple"; }
  std::string scattering() const { return prefix_ + ".scattering"; }
  std::string irradiance() const { return prefix_ + ".irradiance"; }

  // Cached passes (order k >= 2 for the per-order steps).
  std::string transmittance_pass() const { return prefix_ + ".transmittance"; }
  std::string direct_irradiance_pass() const { return prefix_ + ".direct_irradiance"; }
  std::string single_scattering_pass() const { return prefix_ + ".single_scattering"; }
  std::string irradiance_zero_pass() const { return prefix_ + ".irradiance_zero"; }  ///< one order only
  std::string scattering_density_pass(uint32_t k) const { return prefix_ + ".scattering_density." + std::to_string(k); }
  std::string indirect_irradiance_pass(uint32_t k) const {
    return prefix_ + ".indirect_irradiance." + std::to_string(k);
  }
  std::string multiple_scattering_pass(uint32_t k) const {
    return prefix_ + ".multiple_scattering." + std::to_string(k);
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
  static std::string sum_scattering() { return "atmosphere.spectral_sum.scattering"; }
  static std::string sum_single_mie() { return "atmosphere.spectral_sum.single_mie"; }
  static std::string pass(uint32_t band) { return "atmosphere.spectral_projection." + std::to_string(band); }
  static std::string stage() { return "atmosphere.projection"; }
  /// The stage of the bands' shared transmittance table.
  static std::string transmittance_stage() { return "atmosphere.transmittance"; }
};

}  // namespace skyglass::passes::atmosphere
