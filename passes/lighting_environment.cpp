#include "passes/lighting_environment.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "passes/atmosphere/frame_blocks.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shared/bindings.hpp"

namespace skyglass::passes {
namespace {

constexpr LightingInput k_atmosphere_inputs = LightingInput::Transmittance | LightingInput::Scattering |
                                              LightingInput::Irradiance | LightingInput::SkyView |
                                              LightingInput::AerialFroxels;
constexpr LightingInput k_fast_inputs = LightingInput::SkyView | LightingInput::AerialFroxels;

// Every input's bindings, in LIGHTING_ENV_BINDING_* order.
struct InputBinding {
  LightingInput input;
  uint32_t binding;
};
constexpr InputBinding k_tables[] = {
    {LightingInput::Transmittance, LIGHTING_ENV_BINDING_TRANSMITTANCE},
    {LightingInput::Scattering, LIGHTING_ENV_BINDING_SCATTERING},
    {LightingInput::Scattering, LIGHTING_ENV_BINDING_SINGLE_MIE},
    {LightingInput::Irradiance, LIGHTING_ENV_BINDING_IRRADIANCE},
    {LightingInput::SkyView, LIGHTING_ENV_BINDING_SKY_VIEW},
    {LightingInput::AerialFroxels, LIGHTING_ENV_BINDING_AERIAL_INSCATTER},
    {LightingInput::AerialFroxels, LIGHTING_ENV_BINDING_AERIAL_TRANSMITTANCE},
};

}  // namespace

LightingInput LightingLayout::present() const {
  LightingInput p = inputs & (LightingInput::Uniforms | LightingInput::Shadow);
  if (!atmosphere) return p;
  const LightingInput tables = inputs & k_atmosphere_inputs;
  return p | (fast ? tables
                   : static_cast<LightingInput>(static_cast<uint8_t>(tables) & ~static_cast<uint8_t>(k_fast_inputs)));
}

std::vector<core::DescriptorBinding> LightingLayout::bindings(VkShaderStageFlags stages) const {
  const LightingInput p = present();
  std::vector<core::DescriptorBinding> b;
  if (has_input(p, LightingInput::Uniforms)) {
    b.push_back({LIGHTING_ENV_BINDING_LIGHTING,
                 atmosphere ? k_atmosphere_frame_block_descriptor : VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, stages});
    if (atmosphere) b.push_back({LIGHTING_ENV_BINDING_ATMOSPHERE, k_atmosphere_frame_block_descriptor, stages});
  }
  for (const InputBinding& t : k_tables)
    if (has_input(p, t.input)) b.push_back({t.binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, stages});
  if (has_input(p, LightingInput::Shadow)) {
    b.push_back({LIGHTING_ENV_BINDING_SHADOW, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, stages});
    b.push_back({LIGHTING_ENV_BINDING_SHADOW_MAP, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, stages});
    b.push_back({LIGHTING_ENV_BINDING_SHADOW_DEPTH, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, stages});
  }
  return b;
}

LightingEnvironment LightingEnvironment::read(rg::PassBuilder& b, LightingInput inputs, rg::Stage stages) const {
  const LightingInput p = layout(inputs).present();
  LightingEnvironment e = *this;
  const auto sampled = [&](rg::ImageHandle& h) { h = b.read(h, rg::Access::Sampled, stages); };
  if (has_input(p, LightingInput::Uniforms)) {
    e.uniforms = b.read(uniforms, atmosphere ? k_atmosphere_frame_block_access : rg::Access::UniformBuffer, stages);
    if (atmosphere) e.luts.uniforms = b.read(luts.uniforms, k_atmosphere_frame_block_access, stages);
  }
  if (has_input(p, LightingInput::Transmittance)) sampled(e.luts.transmittance);
  if (has_input(p, LightingInput::Scattering)) {
    sampled(e.luts.scattering);
    sampled(e.luts.single_mie);
  }
  if (has_input(p, LightingInput::Irradiance)) sampled(e.luts.irradiance);
  if (has_input(p, LightingInput::SkyView)) sampled(e.fast_sky.sky_view);
  if (has_input(p, LightingInput::AerialFroxels)) {
    sampled(e.fast_sky.aerial_inscatter);
    sampled(e.fast_sky.aerial_transmittance);
  }
  if (has_input(p, LightingInput::Shadow)) {
    e.shadow.uniforms = b.read(shadow.uniforms, rg::Access::UniformBuffer, stages);
    sampled(e.shadow.map);
  }
  return e;
}

void LightingEnvironment::write(core::DescriptorWriter& writer, const rg::PassContext& pc, LightingInput inputs) const {
  const LightingInput p = layout(inputs).present();
  if (has_input(p, LightingInput::Uniforms)) {
    writer.buffer(LIGHTING_ENV_BINDING_LIGHTING, pc.buffer(uniforms).handle());
    if (atmosphere) writer.buffer(LIGHTING_ENV_BINDING_ATMOSPHERE, pc.buffer(luts.uniforms).handle());
  }
  const auto table = [&](uint32_t binding, rg::ImageHandle h) {
    writer.image(binding, pc.image(h).view(), pc.layout(h), lut_sampler);
  };
  if (has_input(p, LightingInput::Transmittance)) table(LIGHTING_ENV_BINDING_TRANSMITTANCE, luts.transmittance);
  if (has_input(p, LightingInput::Scattering)) {
    table(LIGHTING_ENV_BINDING_SCATTERING, luts.scattering);
    table(LIGHTING_ENV_BINDING_SINGLE_MIE, luts.single_mie);
  }
  if (has_input(p, LightingInput::Irradiance)) table(LIGHTING_ENV_BINDING_IRRADIANCE, luts.irradiance);
  if (has_input(p, LightingInput::SkyView)) table(LIGHTING_ENV_BINDING_SKY_VIEW, fast_sky.sky_view);
  if (has_input(p, LightingInput::AerialFroxels)) {
    table(LIGHTING_ENV_BINDING_AERIAL_INSCATTER, fast_sky.aerial_inscatter);
    table(LIGHTING_ENV_BINDING_AERIAL_TRANSMITTANCE, fast_sky.aerial_transmittance);
  }
  if (has_input(p, LightingInput::Shadow)) {
    writer.buffer(LIGHTING_ENV_BINDING_SHADOW, pc.buffer(shadow.uniforms).handle());
    const core::Image& map = pc.image(shadow.map);
    writer.image(LIGHTING_ENV_BINDING_SHADOW_MAP, map.view(), pc.layout(shadow.map), shadow.compare);
    writer.image(LIGHTING_ENV_BINDING_SHADOW_DEPTH, map.view(), pc.layout(shadow.map), shadow.depth);
  }
}

}  // namespace skyglass::passes
