#include "passes/atmosphere/scattering_density_node.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/bindings.hpp"

namespace skyglass::passes::atmosphere {

ScatteringDensityNode::ScatteringDensityNode(core::Context& ctx)
    : layout_(make_layout(
          ctx, "atmosphere.scattering_density",
          {{ATMOSPHERE_SCATTERING_DENSITY_BINDING_TRANSMITTANCE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
           {ATMOSPHERE_SCATTERING_DENSITY_BINDING_SINGLE_RAYLEIGH, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
           {ATMOSPHERE_SCATTERING_DENSITY_BINDING_SINGLE_MIE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
           {ATMOSPHERE_SCATTERING_DENSITY_BINDING_MULTIPLE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
           {ATMOSPHERE_SCATTERING_DENSITY_BINDING_IRRADIANCE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
           {ATMOSPHERE_SCATTERING_DENSITY_BINDING_OUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}})),
      pipeline_(ctx, layout_,
                core::ComputePipelineDesc{"atmosphere.scattering_density",
                                          shaders::name(shaders::ShaderId::atmosphere_scattering_density_comp)}) {}

rg::ImageHandle ScatteringDensityNode::add(rg::RenderGraph& graph, const NodeInputs& in, const DensityInputs& inputs,
                                           uint64_t cache_key) const {
  struct Data {
    rg::BufferHandle uniforms;
    rg::ImageHandle transmittance, rayleigh, mie, multiple, irradiance, out;
    VkSampler sampler = VK_NULL_HANDLE;
    atmo::ScatteringSize target, source;
    uint32_t order = 2, directions = 16;
  };
  const atmo::LutSettings& s = *in.settings;
  const atmo::ScatteringSize grid = atmo::resolved_density_size(s);
  const rg::ImageHandle density = inputs.target.valid()
                                      ? inputs.target
                                      : graph.persistent_image(in.names.scattering_density(), table4d(grid, k_fp32));
  const rg::PersistentId pass_id = in.names.scattering_density_pass(inputs.order);
  const Data& data = graph.add_pass<Data>(
      pass_id.name(), rg::PassType::Compute,
      [&](rg::PassBuilder& b, Data& d) {
        d.uniforms = declare_node_pass(b, in, pass_id, cache_key);
        d.transmittance = b.read(inputs.transmittance, rg::Access::Sampled, rg::Stage::Compute);
        if (inputs.order == 2) {
          d.rayleigh = b.read(inputs.single_rayleigh, rg::Access::Sampled, rg::Stage::Compute);
          d.mie = b.read(inputs.single_mie, rg::Access::Sampled, rg::Stage::Compute);
          d.multiple = d.rayleigh;  // unused binding: any sampled table will do
        } else {
          d.multiple = b.read(inputs.previous_multiple, rg::Access::Sampled, rg::Stage::Compute);
          d.rayleigh = d.mie = d.multiple;
        }
        d.irradiance = b.read(inputs.previous_irradiance, rg::Access::Sampled, rg::Stage::Compute);
        d.out = b.write(density, rg::Access::StorageImageWrite, rg::Stage::Compute);
        d.sampler = in.linear;
        d.target = grid;
        d.source = s.scattering;
        d.order = inputs.order;
        d.directions = s.density_directions;
      },
      [this](const Data& d, rg::PassContext& pc) {
        gpu::AtmospherePrecomputeConstants constants{};
        constants.target_size = size4(d.target);
        constants.source_size = size4(d.source);
        constants.params = {d.order, d.directions, 0u, 0u};
        // One workgroup per (mu_s, r): it shares the incident radiance of all (mu, nu) texels.
        NodeDispatch(pc, pipeline_, d.uniforms)
            .sampled(ATMOSPHERE_SCATTERING_DENSITY_BINDING_TRANSMITTANCE, d.transmittance, d.sampler)
            .sampled(ATMOSPHERE_SCATTERING_DENSITY_BINDING_SINGLE_RAYLEIGH, d.rayleigh, d.sampler)
            .sampled(ATMOSPHERE_SCATTERING_DENSITY_BINDING_SINGLE_MIE, d.mie, d.sampler)
            .sampled(ATMOSPHERE_SCATTERING_DENSITY_BINDING_MULTIPLE, d.multiple, d.sampler)
            .sampled(ATMOSPHERE_SCATTERING_DENSITY_BINDING_IRRADIANCE, d.irradiance, d.sampler)
            .storage(ATMOSPHERE_SCATTERING_DENSITY_BINDING_OUT, d.out)
            .dispatch(constants, d.target.mu_s, d.target.r, 1);
      });
  return data.out;
}

}  // namespace skyglass::passes::atmosphere
