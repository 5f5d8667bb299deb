#include "passes/atmosphere/transmittance_node.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/bindings.hpp"

namespace skyglass::passes::atmosphere {

TransmittanceNode::TransmittanceNode(core::Context& ctx)
    : layout_(make_layout(ctx, "atmosphere.transmittance",
                          {{ATMOSPHERE_TRANSMITTANCE_BINDING_OUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}})),
      pipeline_(ctx, layout_,
                core::ComputePipelineDesc{"atmosphere.transmittance",
                                          shaders::name(shaders::ShaderId::atmosphere_transmittance_comp)}) {}

rg::ImageHandle TransmittanceNode::add(rg::RenderGraph& graph, const NodeInputs& in, uint64_t cache_key) const {
  struct Data {
    rg::BufferHandle uniforms;
    rg::ImageHandle out;
    uint32_t width = 0, height = 0;
  };
  const atmo::LutSettings& s = *in.settings;
  const rg::ImageHandle table =
      graph.persistent_image(in.names.transmittance(), table2d(s.transmittance_width, s.transmittance_height));
  const Data& data = graph.add_pass<Data>(
      in.names.transmittance_pass(), rg::PassType::Compute,
      [&](rg::PassBuilder& b, Data& d) {
        d.uniforms = b.read(in.uniforms, rg::Access::UniformBuffer, rg::Stage::Compute);
        d.out = b.write(table, rg::Access::StorageImageWrite, rg::Stage::Compute);
        d.width = s.transmittance_width;
        d.height = s.transmittance_height;
        b.set_cache_key(cache_key);
      },
      [this](const Data& d, rg::PassContext& pc) {
        pipeline_.bind(pc.cmd());
        core::DescriptorWriter(layout_)
            .buffer(ATMOSPHERE_NODE_BINDING_UNIFORMS, pc.buffer(d.uniforms).handle())
            .image(ATMOSPHERE_TRANSMITTANCE_BINDING_OUT, pc.image(d.out).view(), pc.layout(d.out))
            .push(pc.context(), pc.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE);
        gpu::AtmospherePrecomputeConstants constants{};
        vkCmdPushConstants(pc.cmd(), layout_.handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(constants), &constants);
        vkCmdDispatch(pc.cmd(), groups(d.width, 8), groups(d.height, 8), 1);
      });
  return data.out;
}

}  // namespace skyglass::passes::atmosphere
