#include "passes/atmosphere/sky_query_node.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/bindings.hpp"

namespace skyglass::passes::atmosphere {

SkyQueryNode::SkyQueryNode(core::Context& ctx)
    : layout_(make_layout(ctx, "atmosphere.query",
                          {{ATMOSPHERE_QUERY_BINDING_TRANSMITTANCE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                           {ATMOSPHERE_QUERY_BINDING_SCATTERING, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                           {ATMOSPHERE_QUERY_BINDING_SINGLE_MIE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                           {ATMOSPHERE_QUERY_BINDING_IRRADIANCE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                           {ATMOSPHERE_QUERY_BINDING_QUERIES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                           {ATMOSPHERE_QUERY_BINDING_RESULTS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
                          sizeof(gpu::AtmosphereQueryConstants))),
      pipeline_(
          ctx, layout_,
          core::ComputePipelineDesc{"atmosphere.query", shaders::name(shaders::ShaderId::atmosphere_query_comp)}) {}

void SkyQueryNode::add(rg::RenderGraph& graph, const LutHandles& luts, VkSampler linear, rg::BufferHandle queries,
                       rg::BufferHandle results, uint32_t count, QueryMode mode) const {
  struct Data {
    rg::BufferHandle uniforms, queries, results;
    rg::ImageHandle transmittance, scattering, single_mie, irradiance;
    VkSampler sampler = VK_NULL_HANDLE;
    uint32_t count = 0, mode = 0;
  };
  graph.add_pass<Data>(
      "atmosphere.query", rg::PassType::Compute,
      [&](rg::PassBuilder& b, Data& d) {
        d.uniforms = b.read(luts.uniforms, rg::Access::UniformBuffer, rg::Stage::Compute);
        d.transmittance = b.read(luts.transmittance, rg::Access::Sampled, rg::Stage::Compute);
        d.scattering = b.read(luts.scattering, rg::Access::Sampled, rg::Stage::Compute);
        d.single_mie = b.read(luts.single_mie, rg::Access::Sampled, rg::Stage::Compute);
        d.irradiance = b.read(luts.irradiance, rg::Access::Sampled, rg::Stage::Compute);
        d.queries = b.read(queries, rg::Access::StorageBufferRead, rg::Stage::Compute);
        d.results = b.write(results, rg::Access::StorageBufferWrite, rg::Stage::Compute);
        d.sampler = linear;
        d.count = count;
        d.mode = static_cast<uint32_t>(mode);
        b.set_side_effect();
      },
      [this](const Data& d, rg::PassContext& pc) {
        gpu::AtmosphereQueryConstants constants{};
        constants.params = {d.count, d.mode, 0u, 0u};
        NodeDispatch(pc, pipeline_, d.uniforms)
            .sampled(ATMOSPHERE_QUERY_BINDING_TRANSMITTANCE, d.transmittance, d.sampler)
            .sampled(ATMOSPHERE_QUERY_BINDING_SCATTERING, d.scattering, d.sampler)
            .sampled(ATMOSPHERE_QUERY_BINDING_SINGLE_MIE, d.single_mie, d.sampler)
            .sampled(ATMOSPHERE_QUERY_BINDING_IRRADIANCE, d.irradiance, d.sampler)
            .buffer(ATMOSPHERE_QUERY_BINDING_QUERIES, d.queries)
            .buffer(ATMOSPHERE_QUERY_BINDING_RESULTS, d.results)
            .dispatch(constants, groups(d.count, 64), 1, 1);
      });
}

}  // namespace skyglass::passes::atmosphere
