#include "passes/atmosphere/atmosphere_luts.hpp"

#include "rendergraph/executor/imports.hpp"

#include "engine/atmosphere/gpu_uniforms.hpp"
#include "engine/atmosphere/spectrum.hpp"
#include "engine/core/context.hpp"
#include "passes/atmosphere/frame_blocks.hpp"

#include <cstring>
#include <stdexcept>

namespace skyglass::passes::atmosphere {
namespace {
// The host writes the uniforms before the frame is submitted; submission makes them visible.
constexpr rg::ResourceState k_host_written{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_WRITE_BIT,
                                           VK_IMAGE_LAYOUT_UNDEFINED};

}  // namespace

AtmosphereLuts::AtmosphereLuts(core::Context& ctx)
    : ctx_(ctx),
      linear_(ctx, VK_FILTER_LINEAR, VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST,
              VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
              VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, 0.0f),
      uniforms_(ctx, sizeof(gpu::AtmosphereUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | k_atmosphere_frame_block_usage,
                core::MemoryUsage::Upload, k_uniforms_name),
      transmittance_(ctx),
      direct_irradiance_(ctx),
      single_scattering_(ctx),
      density_(ctx),
      indirect_irradiance_(ctx),
      multiple_scattering_(ctx),
      order_contribution_(ctx),
      projection_(ctx) {
  configure(atmo::earth(), atmo::LutSettings{});
}

void AtmosphereLuts::configure(const atmo::AtmosphereParameters& params, const atmo::LutSettings& settings) {
  const gpu::AtmosphereUniforms u = atmo::make_uniforms(params, settings);  // validates both
  std::vector<Band> bands;
  if (settings.wavelengths > 3) {
    // One precomputation per band of three sampled wavelengths, each with the
    // parameters at its wavelengths, projected onto the channels (spectrum.hpp).
    const std::vector<double> nm = atmo::sampled_wavelengths(settings.wavelengths);
    const std::vector<atmo::Rgb> w = atmo::channel_projection(nm);
    atmo::Hasher all;
    for (size_t b = 0; b < nm.size() / 3; ++b) {
      const atmo::AtmosphereParameters at_band = atmo::parameters_at(params, {nm[3 * b], nm[3 * b + 1], nm[3 * b + 2]});
      Band band;
      band.uniforms = atmo::make_uniforms(at_band, settings);
      band.keys = atmo::cache_keys(at_band, settings);
      for (size_t c = 0; c < 3; ++c)
        for (size_t i = 0; i < 3; ++i) band.weights[c][i] = w[3 * b + i][c];
      all.add(band.keys.multiple_base).add(band.weights[0]).add(band.weights[1]).add(band.weights[2]);
      bands.push_back(band);
    }
    // Any band's change reruns every projection: the first one overwrites the sum.
    for (size_t b = 0; b < bands.size(); ++b) bands[b].projection_key = atmo::Hasher().add(all.value()).add(uint64_t(b)).value();
  }
  std::memcpy(uniforms_.mapped(), &u, sizeof u);
  while (band_uniforms_.size() < bands.size())
    band_uniforms_.push_back(std::make_unique<core::Buffer>(
        ctx_, sizeof(gpu::AtmosphereUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, core::MemoryUsage::Upload,
        band_uniforms_name(band_uniforms_.size())));
  for (size_t b = 0; b < bands.size(); ++b)
    std::memcpy(band_uniforms_[b]->mapped(), &bands[b].uniforms, sizeof(gpu::AtmosphereUniforms));
  const atmo::CacheKeys keys = atmo::cache_keys(params, settings);
  if (!(keys == keys_)) adaptive_orders_ = 0;  // new tables: the old count says nothing about them
  params_ = params;
  settings_ = settings;
  keys_ = keys;
  bands_ = std::move(bands);
}

std::string AtmosphereLuts::band_uniforms_name(size_t band) {
  return std::string(k_uniforms_name) + ".band" + std::to_string(band);
}

LutHandles AtmosphereLuts::add(rg::RenderGraph& graph) const {
  if (!settings_.adaptive) return add(graph, settings_.orders);
  if (adaptive_orders_ == 0)
    throw std::logic_error(
        "AtmosphereLuts::add: adaptive orders are not resolved yet; run passes::atmosphere::run_frame() once "
        "(it measures each order) or use a fixed LutSettings::orders");
  return add(graph, adaptive_orders_);
}

void AtmosphereLuts::add_order_contribution(rg::RenderGraph& graph, const LutHandles& h,
                                            rg::BufferHandle result) const {
  if (h.orders < 2 || !h.last_delta.valid())
    throw std::invalid_argument("AtmosphereLuts::add_order_contribution: needs the handles of orders >= 2");
  NodeInputs in;
  in.uniforms = h.uniforms;
  in.linear = linear_.handle();
  in.settings = &settings_;
  order_contribution_.add(graph, in, h.orders, h.last_delta, h.scattering, result);
}

LutHandles AtmosphereLuts::add(rg::RenderGraph& graph, uint32_t orders) const {
  if (orders < 1) throw std::invalid_argument("AtmosphereLuts::add: orders must be >= 1");
  NodeInputs in;
  in.uniforms = rg::import_buffer(graph, uniforms_, k_host_written);
  in.linear = linear_.handle();
  in.settings = &settings_;
  if (bands_.empty()) return add_precomputation(graph, in, keys_, orders);

  // More wavelengths: the renderer's transmittance stays at the channels'
  // wavelengths (the sun, and the attenuation of surfaces); the radiance tables
  // are the projected sums of the bands'.
  LutHandles out;
  out.uniforms = in.uniforms;
  out.orders = orders;
  out.transmittance = transmittance_.add(graph, in, keys_.transmittance);
  ProjectedTables sum;
  for (size_t b = 0; b < bands_.size(); ++b) {
    NodeInputs band_in = in;
    band_in.uniforms = rg::import_buffer(graph, *band_uniforms_[b], k_host_written);
    band_in.names = PrecomputationNames::band(uint32_t(b));
    const LutHandles band = add_precomputation(graph, band_in, bands_[b].keys, orders);
    sum = projection_.add(graph, in, uint32_t(b), b + 1 == bands_.size(),
                          BandTables{band.scattering, band.single_mie, band.irradiance, bands_[b].weights}, sum,
                          bands_[b].projection_key);
  }
  out.scattering = sum.scattering;
  out.single_mie = sum.single_mie;
  out.irradiance = sum.irradiance;
  return out;
}

LutHandles AtmosphereLuts::add_precomputation(rg::RenderGraph& graph, const NodeInputs& in,
                                              const atmo::CacheKeys& keys, uint32_t orders) const {
  LutHandles out;
  out.uniforms = in.uniforms;
  out.orders = orders;
  out.transmittance = transmittance_.add(graph, in, keys.transmittance);
  const rg::ImageHandle direct = direct_irradiance_.add(graph, in, out.transmittance, keys.direct_irradiance);
  const SingleScattering single = single_scattering_.add(graph, in, out.transmittance, keys.single_scattering);
  out.single_mie = single.mie;
  if (orders == 1) {
    out.scattering = single.rayleigh;
    out.irradiance = indirect_irradiance_.add_zero(graph, in, keys.for_order(keys.direct_irradiance, 1, 0));
    return out;
  }
  rg::ImageHandle ground_irradiance = direct, previous_multiple, density;
  for (uint32_t k = 2; k <= orders; ++k) {
    DensityInputs density_in{k, out.transmittance, single.rayleigh, single.mie, previous_multiple, ground_irradiance,
                             density};
    density = density_.add(graph, in, density_in, keys.for_order(keys.multiple_base, k, 0));
    IndirectInputs indirect_in{k, single.rayleigh, single.mie, previous_multiple, out.irradiance, ground_irradiance};
    const IndirectIrradiance indirect =
        indirect_irradiance_.add(graph, in, indirect_in, keys.for_order(keys.multiple_base, k, 1));
    out.irradiance = indirect.irradiance;
    ground_irradiance = indirect.delta;
    MultipleInputs multiple_in{k, out.transmittance, density, single.rayleigh, out.scattering, previous_multiple};
    const MultipleScattering multiple =
        multiple_scattering_.add(graph, in, multiple_in, keys.for_order(keys.multiple_base, k, 2));
    out.scattering = multiple.scattering;
    previous_multiple = multiple.delta;
    out.last_delta = multiple.delta;
  }
  return out;
}

std::vector<CacheStage> AtmosphereLuts::cache_stages(uint32_t orders) const {
  // Mirrors add_precomputation, with the names its nodes declare
  // (PrecomputationNames): the single-scattering steps (what a change of ground
  // albedo or of the order count leaves valid) apart from the orders >= 2.
  std::vector<CacheStage> stages;
  const auto precomputation = [&](const PrecomputationNames& n) {
    stages.push_back({n.base_stage(),
                      {n.transmittance_pass(), n.direct_irradiance_pass(), n.single_scattering_pass()},
                      {n.transmittance(), n.direct_irradiance(), n.single_rayleigh(), n.single_mie()},
                      {}});
    CacheStage multiple{n.multiple_stage(), {}, {}, {}};
    if (orders == 1) {
      multiple.passes = {n.irradiance_zero_pass()};
      multiple.tables = {n.irradiance()};
    } else {
      for (uint32_t k = 2; k <= orders; ++k)
        for (const rg::PersistentId& pass :
             {n.scattering_density_pass(k), n.indirect_irradiance_pass(k), n.multiple_scattering_pass(k)})
          multiple.passes.push_back(pass);
      multiple.tables = {n.scattering(), n.irradiance()};
      multiple.scratch = {n.scattering_density(), n.delta_irradiance(), n.delta_multiple()};
    }
    stages.push_back(std::move(multiple));
  };
  const PrecomputationNames whole;
  if (bands_.empty()) {
    precomputation(whole);
    return stages;
  }
  stages.push_back({ProjectionNames::transmittance_stage(), {whole.transmittance_pass()}, {whole.transmittance()}, {}});
  CacheStage projection{ProjectionNames::stage(),
                        {},
                        {whole.scattering(), whole.single_mie(), whole.irradiance()},
                        {ProjectionNames::sum_scattering(), ProjectionNames::sum_single_mie()}};
  for (size_t b = 0; b < bands_.size(); ++b) {
    precomputation(PrecomputationNames::band(uint32_t(b)));
    projection.passes.push_back(ProjectionNames::pass(uint32_t(b)));
  }
  stages.push_back(std::move(projection));
  return stages;
}


}  // namespace skyglass::passes::atmosphere
