#include "passes/atmosphere/direct_irradiance_node.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/bindings.hpp"

namespace skyglass::passes::atmosphere {

DirectIrradianceNode::DirectIrradianceNode(core::Context& ctx)
    : layout_(
          make_layout(ctx, "atmosphere.direct_irradiance",
                      {{ATMOSPHERE_DIRECT_IRRADIANCE_BINDING_TRANSMITTANCE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                       {ATMOSPHERE_DIRECT_IRRADIANCE_BINDING_OUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}})),
      pipeline_(ctx, layout_,
                core::ComputePipelineDesc{"atmosphere.direct_irradiance",
                                          shaders::name(shaders::ShaderId::atmosphere_direct_irradiance_comp)}) {}

rg::ImageHandle DirectIrradianceNode::add(rg::RenderGraph& graph, const NodeInputs& in, rg::ImageHandle transmittance,
                                          uint64_t cache_key) const {
  struct Data {
    rg::BufferHandle uniforms;
    rg::ImageHandle transmittance, out;
    VkSampler sampler = VK_NULL_HANDLE;
    uint32_t width = 0, height = 0;
  };
  const atmo::LutSettings& s = *in.settings;
  const rg::ImageHandle table =
      graph.persistent_image(in.names.direct_irradiance(), table2d(s.irradiance_width, s.irradiance_height));
  const rg::PersistentId pass_id = in.names.direct_irradiance_pass();
  const Data& data = graph.add_pass<Data>(
      pass_id.name(), rg::PassType::Compute,
      [&](rg::PassBuilder& b, Data& d) {
        d.uniforms = declare_node_pass(b, in, pass_id, cache_key);
        d.transmittance = b.read(transmittance, rg::Access::Sampled, rg::Stage::Compute);
        d.out = b.write(table, rg::Access::StorageImageWrite, rg::Stage::Compute);
        d.sampler = in.linear;
        d.width = s.irradiance_width;
        d.height = s.irradiance_height;
      },
      [this](const Data& d, rg::PassContext& pc) {
        NodeDispatch(pc, pipeline_, d.uniforms)
            .sampled(ATMOSPHERE_DIRECT_IRRADIANCE_BINDING_TRANSMITTANCE, d.transmittance, d.sampler)
            .storage(ATMOSPHERE_DIRECT_IRRADIANCE_BINDING_OUT, d.out)
            .dispatch(gpu::AtmospherePrecomputeConstants{}, groups(d.width, 8), groups(d.height, 8), 1);
      });
  return data.out;
}

}  // namespace skyglass::passes::atmosphere
