#include "passes/atmosphere/multiple_scattering_node.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/bindings.hpp"

namespace skyglass::passes::atmosphere {

MultipleScatteringNode::MultipleScatteringNode(core::Context& ctx)
    : layout_(make_layout(
          ctx, "atmosphere.multiple_scattering",
          {{ATMOSPHERE_MULTIPLE_SCATTERING_BINDING_TRANSMITTANCE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
           {ATMOSPHERE_MULTIPLE_SCATTERING_BINDING_DENSITY, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
           {ATMOSPHERE_MULTIPLE_SCATTERING_BINDING_DELTA, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
           {ATMOSPHERE_MULTIPLE_SCATTERING_BINDING_SCATTERING, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
           {ATMOSPHERE_MULTIPLE_SCATTERING_BINDING_SINGLE_RAYLEIGH, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}})),
      fp16_(ctx, layout_,
            core::ComputePipelineDesc{"atmosphere.multiple_scattering.fp16",
                                      shaders::name(shaders::ShaderId::atmosphere_multiple_scattering_fp16_comp)}),
      fp32_(ctx, layout_,
            core::ComputePipelineDesc{"atmosphere.multiple_scattering.fp32",
                                      shaders::name(shaders::ShaderId::atmosphere_multiple_scattering_fp32_comp)}) {}

MultipleScattering MultipleScatteringNode::add(rg::RenderGraph& graph, const NodeInputs& in,
                                               const MultipleInputs& inputs, uint64_t cache_key) const {
  struct Data {
    rg::BufferHandle uniforms;
    rg::ImageHandle transmittance, density, single_rayleigh, delta, scattering;
    VkSampler sampler = VK_NULL_HANDLE;
    atmo::ScatteringSize target, density_size;
    uint32_t order = 2, segments = 50;
    bool fp32 = false;
  };
  const atmo::LutSettings& s = *in.settings;
  const rg::ImageHandle delta = inputs.order == 2
                                    ? graph.persistent_image(in.names.delta_multiple(), table4d(s.scattering, k_fp32))
                                    : inputs.previous_delta;
  const rg::ImageHandle scattering =
      inputs.order == 2 ? graph.persistent_image(in.names.scattering(), table4d(s.scattering, scattering_format(s)))
                        : inputs.scattering;
  const rg::PersistentId pass_id = in.names.multiple_scattering_pass(inputs.order);
  const Data& data = graph.add_pass<Data>(
      pass_id.name(), rg::PassType::Compute,
      [&](rg::PassBuilder& b, Data& d) {
        d.uniforms = declare_node_pass(b, in, pass_id, cache_key);
        d.transmittance = b.read(inputs.transmittance, rg::Access::Sampled, rg::Stage::Compute);
        d.density = b.read(inputs.density, rg::Access::Sampled, rg::Stage::Compute);
        d.single_rayleigh = b.read(inputs.single_rayleigh, rg::Access::StorageImageRead, rg::Stage::Compute);
        d.delta = b.write(delta, rg::Access::StorageImageWrite, rg::Stage::Compute);
        d.scattering =
            b.write(scattering, inputs.order == 2 ? rg::Access::StorageImageWrite : rg::Access::StorageImageReadWrite,
                    rg::Stage::Compute);
        d.sampler = in.linear;
        d.fp32 = s.fp32_scattering;
        d.target = s.scattering;
        d.density_size = atmo::resolved_density_size(s);
        d.order = inputs.order;
        d.segments = s.multiple_segments;
      },
      [this](const Data& d, rg::PassContext& pc) {
        gpu::AtmospherePrecomputeConstants constants{};
        constants.target_size = size4(d.target);
        constants.source_size = size4(d.density_size);
        constants.params = {d.order, 0u, d.order == 2 ? 1u : 0u, d.segments};
        NodeDispatch(pc, d.fp32 ? fp32_ : fp16_, d.uniforms)
            .sampled(ATMOSPHERE_MULTIPLE_SCATTERING_BINDING_TRANSMITTANCE, d.transmittance, d.sampler)
            .sampled(ATMOSPHERE_MULTIPLE_SCATTERING_BINDING_DENSITY, d.density, d.sampler)
            .storage(ATMOSPHERE_MULTIPLE_SCATTERING_BINDING_DELTA, d.delta)
            .storage(ATMOSPHERE_MULTIPLE_SCATTERING_BINDING_SCATTERING, d.scattering)
            .storage(ATMOSPHERE_MULTIPLE_SCATTERING_BINDING_SINGLE_RAYLEIGH, d.single_rayleigh)
            .dispatch(constants, groups(d.target.nu * d.target.mu_s, 8), groups(d.target.mu, 8), d.target.r);
      });
  return {data.delta, data.scattering};
}

}  // namespace skyglass::passes::atmosphere
