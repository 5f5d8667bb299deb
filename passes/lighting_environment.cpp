#include "passes/lighting_environment.hpp"

#include "passes/atmosphere/frame_blocks.hpp"

namespace skyglass::passes {

LightingEnvironment LightingEnvironment::read(rg::PassBuilder& b, LightingInput inputs, rg::Stage stages) const {
  LightingEnvironment e = *this;
  const auto sampled = [&](rg::ImageHandle& h) { h = b.read(h, rg::Access::Sampled, stages); };
  if (has_input(inputs, LightingInput::Uniforms))
    e.uniforms = b.read(uniforms, atmosphere ? k_atmosphere_frame_block_access : rg::Access::UniformBuffer, stages);
  if (!atmosphere) return e;
  if (has_input(inputs, LightingInput::Uniforms))
    e.luts.uniforms = b.read(luts.uniforms, k_atmosphere_frame_block_access, stages);
  if (has_input(inputs, LightingInput::Transmittance)) sampled(e.luts.transmittance);
  if (has_input(inputs, LightingInput::Scattering)) {
    sampled(e.luts.scattering);
    sampled(e.luts.single_mie);
  }
  if (has_input(inputs, LightingInput::Irradiance)) sampled(e.luts.irradiance);
  if (fast_sky.valid()) {
    if (has_input(inputs, LightingInput::SkyView)) sampled(e.fast_sky.sky_view);
    if (has_input(inputs, LightingInput::AerialFroxels)) {
      sampled(e.fast_sky.aerial_inscatter);
      sampled(e.fast_sky.aerial_transmittance);
    }
  }
  return e;
}

}  // namespace skyglass::passes
