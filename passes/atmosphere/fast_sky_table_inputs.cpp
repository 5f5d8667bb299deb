#include "passes/atmosphere/fast_sky_table_inputs.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "passes/atmosphere/frame_blocks.hpp"
#include "rendergraph/executor/pass_context.hpp"

namespace skyglass::passes::atmosphere {

core::PipelineLayout fast_sky_table_layout(core::Context& ctx, const std::string& name, bool with_irradiance,
                                           const std::vector<VkDescriptorType>& own) {
  std::vector<core::DescriptorBinding> bindings{
      {k_fast_sky_atmosphere_binding, k_atmosphere_frame_block_descriptor, VK_SHADER_STAGE_COMPUTE_BIT},
      {k_fast_sky_lighting_binding, k_atmosphere_frame_block_descriptor, VK_SHADER_STAGE_COMPUTE_BIT}};
  const uint32_t first_own = fast_sky_first_own_binding(with_irradiance);
  for (uint32_t b = k_fast_sky_first_lut_binding; b < first_own; ++b)
    bindings.push_back({b, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT});
  for (size_t i = 0; i < own.size(); ++i)
    bindings.push_back({first_own + uint32_t(i), own[i], VK_SHADER_STAGE_COMPUTE_BIT});
  return core::PipelineLayout(ctx, name, std::move(bindings), 0, VK_SHADER_STAGE_COMPUTE_BIT);
}

FastSkyTableInputs read_fast_sky_table_inputs(rg::PassBuilder& b, const LutHandles& luts, rg::BufferHandle lighting,
                                              VkSampler linear, bool with_irradiance) {
  FastSkyTableInputs in;
  in.luts.uniforms = b.read(luts.uniforms, k_atmosphere_frame_block_access, rg::Stage::Compute);
  in.lighting = b.read(lighting, k_atmosphere_frame_block_access, rg::Stage::Compute);
  in.luts.transmittance = b.read(luts.transmittance, rg::Access::Sampled, rg::Stage::Compute);
  in.luts.scattering = b.read(luts.scattering, rg::Access::Sampled, rg::Stage::Compute);
  in.luts.single_mie = b.read(luts.single_mie, rg::Access::Sampled, rg::Stage::Compute);
  if (with_irradiance) in.luts.irradiance = b.read(luts.irradiance, rg::Access::Sampled, rg::Stage::Compute);
  in.linear = linear;
  in.with_irradiance = with_irradiance;
  return in;
}

void write_fast_sky_table_inputs(core::DescriptorWriter& writer, const rg::PassContext& pc,
                                 const FastSkyTableInputs& in) {
  const auto lut = [&](uint32_t binding, rg::ImageHandle h) {
    writer.image(binding, pc.image(h).view(), pc.layout(h), in.linear);
  };
  writer.buffer(k_fast_sky_atmosphere_binding, pc.buffer(in.luts.uniforms).handle())
      .buffer(k_fast_sky_lighting_binding, pc.buffer(in.lighting).handle());
  lut(k_fast_sky_first_lut_binding, in.luts.transmittance);
  lut(k_fast_sky_first_lut_binding + 1, in.luts.scattering);
  lut(k_fast_sky_first_lut_binding + 2, in.luts.single_mie);
  if (in.with_irradiance) lut(k_fast_sky_first_lut_binding + 3, in.luts.irradiance);
}

}  // namespace skyglass::passes::atmosphere
