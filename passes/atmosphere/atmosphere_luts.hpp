#pragma once
// AtmosphereLuts: the node group that adds the whole Bruneton precomputation to a
// render graph, one cached node per step: transmittance, direct irradiance,
// single scattering, then for each order k = 2..N scattering density ->
// indirect irradiance (order k-1) -> multiple scattering. Each node's cache key
// covers exactly the parameters it depends on (engine/atmosphere/cache_keys.hpp),
// so an unchanged atmosphere adds no work to a frame.
//
//   AtmosphereLuts luts(ctx);
//   luts.configure(atmosphere::earth(), settings);   // validates, uploads the uniforms
//   LutHandles h = luts.add(graph);                   // every frame
//   ... lighting reads h.transmittance, h.scattering, h.single_mie, h.irradiance, h.uniforms
#include "engine/atmosphere/atmosphere_parameters.hpp"
#include "engine/atmosphere/cache_keys.hpp"
#include "engine/core/buffer.hpp"
#include "engine/core/sampler.hpp"
#include "passes/atmosphere/direct_irradiance_node.hpp"
#include "passes/atmosphere/indirect_irradiance_node.hpp"
#include "passes/atmosphere/multiple_scattering_node.hpp"
#include "passes/atmosphere/order_contribution_node.hpp"
#include "passes/atmosphere/scattering_density_node.hpp"
#include "passes/atmosphere/single_scattering_node.hpp"
#include "passes/atmosphere/spectral_projection_node.hpp"
#include "passes/atmosphere/transmittance_node.hpp"
#include "rendergraph/executor/resource_pool.hpp"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace skyglass::passes::atmosphere {

/// The renderer's inputs. Images are persistent; sample them with linear
/// filtering and clamp-to-edge (sampler()). `uniforms` is the imported
/// AtmosphereUniforms buffer (binding it is the caller's job).
struct LutHandles {
  rg::BufferHandle uniforms;
  rg::ImageHandle transmittance;  ///< 2D RGBA32F
  rg::ImageHandle scattering;     ///< 3D: single Rayleigh + multiple / Rayleigh phase (all orders)
  rg::ImageHandle single_mie;     ///< 3D: single Mie without phase
  rg::ImageHandle irradiance;     ///< 2D RGBA32F, sky only (orders 2..N)
  rg::ImageHandle last_delta;     ///< 3D RGBA32F: the last order's contribution (orders >= 2 only)
  uint32_t orders = 0;
};

/// A group of precomputation passes that a disk cache stores and restores as one
/// file (passes/atmosphere/lut_cache.hpp): restoring `tables` and `scratch` and the
/// passes' keys makes every pass of the group skip as if it had just run.
struct CacheStage {
  std::string name;                  ///< "atmosphere.base", "atmosphere.band1.multiple", ...
  std::vector<rg::PersistentId> passes;  ///< the cached passes (by cache id) whose work the stage replaces
  std::vector<rg::PersistentId> tables;  ///< persistent images stored with their final contents
  /// Persistent images only the stage's own passes read (deltas, density): a
  /// restored stage marks them valid with undefined contents, since a later rerun
  /// of the stage rewrites them before reading (ResourcePool::seed_scratch_image).
  std::vector<rg::PersistentId> scratch;
};

class AtmosphereLuts {
 public:
  static constexpr const char* k_uniforms_name = "atmosphere.uniforms";

  explicit AtmosphereLuts(core::Context& ctx);

  /// Validates (std::invalid_argument naming the field) and uploads the uniforms.
  void configure(const atmo::AtmosphereParameters& params, const atmo::LutSettings& settings);
  /// Declares every node for settings().orders orders, or, with adaptive settings,
  /// for the orders an adaptive precompute chose (run_frame() runs one; until then
  /// this throws std::logic_error, since the count is only known after measuring).
  LutHandles add(rg::RenderGraph& graph) const;
  /// Same, for `orders` orders (adaptive runs add one order at a time).
  LutHandles add(rg::RenderGraph& graph, uint32_t orders) const;
  /// Adaptive orders: declares the measurement of the last order of `h` (h.orders >= 2)
  /// into `result` (OrderContributionNode::k_result_bytes, zeroed by the host).
  void add_order_contribution(rg::RenderGraph& graph, const LutHandles& h, rg::BufferHandle result) const;
  /// Records the orders an adaptive precompute settled on (0 = not known yet).
  void set_adaptive_orders(uint32_t orders) { adaptive_orders_ = orders; }
  uint32_t adaptive_orders() const { return adaptive_orders_; }
  /// The orders add(graph) declares: settings().orders, or the adaptive count (0 = not known yet).
  uint32_t resolved_orders() const { return settings_.adaptive ? adaptive_orders_ : settings_.orders; }
  /// The stages of the graph add(graph, orders) declares, upstream first.
  std::vector<CacheStage> cache_stages(uint32_t orders) const;

  const core::Buffer& uniforms() const { return uniforms_; }
  const core::Sampler& sampler() const { return linear_; }
  const atmo::LutSettings& settings() const { return settings_; }
  const atmo::AtmosphereParameters& parameters() const { return params_; }
  const atmo::CacheKeys& keys() const { return keys_; }

 private:
  /// LutSettings::wavelengths > 3: one band of three sampled wavelengths.
  struct Band {  ///< what a band's frames need: its uniforms, keys and projection
    gpu::AtmosphereUniforms uniforms{};
    atmo::CacheKeys keys;
    std::array<atmo::Rgb, 3> weights{};  ///< [channel][band wavelength]
    uint64_t projection_key = 0;
  };
  static std::string band_uniforms_name(size_t band);
  /// The whole precomputation for one set of uniforms (its names: in.names).
  LutHandles add_precomputation(rg::RenderGraph& graph, const NodeInputs& in, const atmo::CacheKeys& keys,
                                uint32_t orders) const;

  core::Context& ctx_;
  core::Sampler linear_;
  core::Buffer uniforms_;
  TransmittanceNode transmittance_;
  DirectIrradianceNode direct_irradiance_;
  SingleScatteringNode single_scattering_;
  ScatteringDensityNode density_;
  IndirectIrradianceNode indirect_irradiance_;
  MultipleScatteringNode multiple_scattering_;
  OrderContributionNode order_contribution_;
  SpectralProjectionNode projection_;
  std::vector<std::unique_ptr<core::Buffer>> band_uniforms_;
  std::vector<Band> bands_;
  atmo::AtmosphereParameters params_;
  atmo::LutSettings settings_;
  atmo::CacheKeys keys_;
  uint32_t adaptive_orders_ = 0;
};

}  // namespace skyglass::passes::atmosphere
