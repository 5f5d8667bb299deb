#include "passes/atmosphere/indirect_irradiance_node.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/bindings.hpp"

namespace skyglass::passes::atmosphere {

IndirectIrradianceNode::IndirectIrradianceNode(core::Context& ctx)
    : layout_(make_layout(
          ctx, "atmosphere.indirect_irradiance",
          {{ATMOSPHERE_INDIRECT_IRRADIANCE_BINDING_SINGLE_RAYLEIGH, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
           {ATMOSPHERE_INDIRECT_IRRADIANCE_BINDING_SINGLE_MIE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
           {ATMOSPHERE_INDIRECT_IRRADIANCE_BINDING_MULTIPLE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
           {ATMOSPHERE_INDIRECT_IRRADIANCE_BINDING_DELTA, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
           {ATMOSPHERE_INDIRECT_IRRADIANCE_BINDING_IRRADIANCE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}})),
      pipeline_(ctx, layout_,
                core::ComputePipelineDesc{"atmosphere.indirect_irradiance",
                                          shaders::name(shaders::ShaderId::atmosphere_indirect_irradiance_comp)}) {}

IndirectIrradiance IndirectIrradianceNode::add(rg::RenderGraph& graph, const NodeInputs& in,
                                               const IndirectInputs& inputs, uint64_t cache_key) const {
  struct Data {
    rg::BufferHandle uniforms;
    rg::ImageHandle rayleigh, mie, multiple, delta, irradiance;
    VkSampler sampler = VK_NULL_HANDLE;
    atmo::ScatteringSize source;
    uint32_t order = 2, width = 0, height = 0;
  };
  const atmo::LutSettings& s = *in.settings;
  const rg::ImageDesc desc = table2d(s.irradiance_width, s.irradiance_height);
  const rg::ImageHandle delta =
      inputs.order == 2 ? graph.persistent_image(in.names.delta_irradiance(), desc) : inputs.previous_delta;
  const rg::ImageHandle irradiance =
      inputs.order == 2 ? graph.persistent_image(in.names.irradiance(), desc) : inputs.irradiance;
  const rg::PersistentId pass_id = in.names.indirect_irradiance_pass(inputs.order);
  const Data& data = graph.add_pass<Data>(
      pass_id.name(), rg::PassType::Compute,
      [&](rg::PassBuilder& b, Data& d) {
        d.uniforms = declare_node_pass(b, in, pass_id, cache_key);
        if (inputs.order == 2) {
          d.rayleigh = b.read(inputs.single_rayleigh, rg::Access::Sampled, rg::Stage::Compute);
          d.mie = b.read(inputs.single_mie, rg::Access::Sampled, rg::Stage::Compute);
          d.multiple = d.rayleigh;  // unused binding
        } else {
          d.multiple = b.read(inputs.previous_multiple, rg::Access::Sampled, rg::Stage::Compute);
          d.rayleigh = d.mie = d.multiple;
        }
        d.delta = b.write(delta, rg::Access::StorageImageWrite, rg::Stage::Compute);
        d.irradiance = b.write(irradiance,
                               inputs.order == 2 ? rg::Access::StorageImageWrite : rg::Access::StorageImageReadWrite,
                               rg::Stage::Compute);
        d.sampler = in.linear;
        d.source = s.scattering;
        d.order = inputs.order;
        d.width = s.irradiance_width;
        d.height = s.irradiance_height;
      },
      [this](const Data& d, rg::PassContext& pc) {
        gpu::AtmospherePrecomputeConstants constants{};
        constants.source_size = size4(d.source);
        constants.params = {d.order, 0u, d.order == 2 ? 1u : 0u, 0u};
        NodeDispatch(pc, pipeline_, d.uniforms)
            .sampled(ATMOSPHERE_INDIRECT_IRRADIANCE_BINDING_SINGLE_RAYLEIGH, d.rayleigh, d.sampler)
            .sampled(ATMOSPHERE_INDIRECT_IRRADIANCE_BINDING_SINGLE_MIE, d.mie, d.sampler)
            .sampled(ATMOSPHERE_INDIRECT_IRRADIANCE_BINDING_MULTIPLE, d.multiple, d.sampler)
            .storage(ATMOSPHERE_INDIRECT_IRRADIANCE_BINDING_DELTA, d.delta)
            .storage(ATMOSPHERE_INDIRECT_IRRADIANCE_BINDING_IRRADIANCE, d.irradiance)
            .dispatch(constants, groups(d.width, 8), groups(d.height, 8), 1);
      });
  return {data.delta, data.irradiance};
}

rg::ImageHandle IndirectIrradianceNode::add_zero(rg::RenderGraph& graph, const NodeInputs& in,
                                                 uint64_t cache_key) const {
  struct Data {
    rg::ImageHandle irradiance;
  };
  const atmo::LutSettings& s = *in.settings;
  const rg::ImageHandle irradiance =
      graph.persistent_image(in.names.irradiance(), table2d(s.irradiance_width, s.irradiance_height));
  const rg::PersistentId pass_id = in.names.irradiance_zero_pass();
  const Data& data = graph.add_pass<Data>(
      pass_id.name(), rg::PassType::Transfer,
      [&](rg::PassBuilder& b, Data& d) {
        d.irradiance = b.write(irradiance, rg::Access::TransferDst);
        b.set_cache_key(pass_id, cache_key);
      },
      [](const Data& d, rg::PassContext& pc) {
        const VkClearColorValue zero{};
        const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vkCmdClearColorImage(pc.cmd(), pc.image(d.irradiance).handle(), pc.layout(d.irradiance), &zero, 1, &range);
      });
  return data.irradiance;
}

}  // namespace skyglass::passes::atmosphere
