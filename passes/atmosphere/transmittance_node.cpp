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
  const rg::PersistentId pass_id = in.names.transmittance_pass();
  const Data& data = graph.add_pass<Data>(
      pass_id.name(), rg::PassType::Compute,
      [&](rg::PassBuilder& b, Data& d) {
        d.uniforms = declare_node_pass(b, in, pass_id, cache_key);
        d.out = b.write(table, rg::Access::StorageImageWrite, rg::Stage::Compute);
        d.width = s.transmittance_width;
        d.height = s.transmittance_height;
      },
      [this](const Data& d, rg::PassContext& pc) {
        NodeDispatch(pc, pipeline_, d.uniforms)
            .storage(ATMOSPHERE_TRANSMITTANCE_BINDING_OUT, d.out)
            .dispatch(gpu::AtmospherePrecomputeConstants{}, groups(d.width, 8), groups(d.height, 8), 1);
      });
  return data.out;
}

}  // namespace skyglass::passes::atmosphere
