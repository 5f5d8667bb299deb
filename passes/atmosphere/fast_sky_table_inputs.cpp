#include "passes/atmosphere/fast_sky_table_inputs.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "passes/atmosphere/frame_blocks.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shared/bindings.hpp"

namespace skyglass::passes::atmosphere {

core::PipelineLayout fast_sky_table_layout(core::Context& ctx, const std::string& name, bool with_irradiance,
                                           const std::vector<OwnBinding>& own) {
  constexpr VkShaderStageFlags cs = VK_SHADER_STAGE_COMPUTE_BIT;
  constexpr VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  std::vector<core::DescriptorBinding> bindings{
      {FAST_SKY_TABLE_BINDING_ATMOSPHERE, k_atmosphere_frame_block_descriptor, cs},
      {FAST_SKY_TABLE_BINDING_LIGHTING, k_atmosphere_frame_block_descriptor, cs},
      {FAST_SKY_TABLE_BINDING_TRANSMITTANCE, sampled, cs},
      {FAST_SKY_TABLE_BINDING_SCATTERING, sampled, cs},
      {FAST_SKY_TABLE_BINDING_SINGLE_MIE, sampled, cs}};
  if (with_irradiance) bindings.push_back({FAST_SKY_TABLE_BINDING_IRRADIANCE, sampled, cs});
  for (const OwnBinding& b : own) bindings.push_back({b.binding, b.type, cs});
  return core::PipelineLayout(ctx, name, std::move(bindings), 0, cs);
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
  writer.buffer(FAST_SKY_TABLE_BINDING_ATMOSPHERE, pc.buffer(in.luts.uniforms).handle())
      .buffer(FAST_SKY_TABLE_BINDING_LIGHTING, pc.buffer(in.lighting).handle());
  lut(FAST_SKY_TABLE_BINDING_TRANSMITTANCE, in.luts.transmittance);
  lut(FAST_SKY_TABLE_BINDING_SCATTERING, in.luts.scattering);
  lut(FAST_SKY_TABLE_BINDING_SINGLE_MIE, in.luts.single_mie);
  if (in.with_irradiance) lut(FAST_SKY_TABLE_BINDING_IRRADIANCE, in.luts.irradiance);
}

}  // namespace skyglass::passes::atmosphere
