#include "passes/atmosphere/single_scattering_node.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/bindings.hpp"

namespace skyglass::passes::atmosphere {

SingleScatteringNode::SingleScatteringNode(core::Context& ctx)
    : layout_(
          make_layout(ctx, "atmosphere.single_scattering",
                      {{ATMOSPHERE_SINGLE_SCATTERING_BINDING_TRANSMITTANCE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                       {ATMOSPHERE_SINGLE_SCATTERING_BINDING_RAYLEIGH, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                       {ATMOSPHERE_SINGLE_SCATTERING_BINDING_MIE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}})),
      fp16_(ctx, layout_,
            core::ComputePipelineDesc{"atmosphere.single_scattering.fp16",
                                      shaders::name(shaders::ShaderId::atmosphere_single_scattering_fp16_comp)}),
      fp32_(ctx, layout_,
            core::ComputePipelineDesc{"atmosphere.single_scattering.fp32",
                                      shaders::name(shaders::ShaderId::atmosphere_single_scattering_fp32_comp)}) {}

SingleScattering SingleScatteringNode::add(rg::RenderGraph& graph, const NodeInputs& in,
                                           rg::ImageHandle transmittance, uint64_t cache_key) const {
  struct Data {
    rg::BufferHandle uniforms;
    rg::ImageHandle transmittance, rayleigh, mie;
    VkSampler sampler = VK_NULL_HANDLE;
    atmo::ScatteringSize size;
    uint32_t segments = 100;
    bool fp32 = false;
  };
  const atmo::LutSettings& s = *in.settings;
  const rg::ImageDesc desc = table4d(s.scattering, scattering_format(s));
  const rg::ImageHandle rayleigh = graph.persistent_image(in.names.single_rayleigh(), desc);
  const rg::ImageHandle mie = graph.persistent_image(in.names.single_mie(), desc);
  const rg::PersistentId pass_id = in.names.single_scattering_pass();
  const Data& data = graph.add_pass<Data>(
      pass_id.name(), rg::PassType::Compute,
      [&](rg::PassBuilder& b, Data& d) {
        d.uniforms = declare_node_pass(b, in, pass_id, cache_key);
        d.transmittance = b.read(transmittance, rg::Access::Sampled, rg::Stage::Compute);
        d.rayleigh = b.write(rayleigh, rg::Access::StorageImageWrite, rg::Stage::Compute);
        d.mie = b.write(mie, rg::Access::StorageImageWrite, rg::Stage::Compute);
        d.sampler = in.linear;
        d.fp32 = s.fp32_scattering;
        d.size = s.scattering;
        d.segments = s.single_segments;
      },
      [this](const Data& d, rg::PassContext& pc) {
        gpu::AtmospherePrecomputeConstants constants{};
        constants.target_size = size4(d.size);
        constants.params = {1u, 0u, 0u, d.segments};
        NodeDispatch(pc, d.fp32 ? fp32_ : fp16_, d.uniforms)
            .sampled(ATMOSPHERE_SINGLE_SCATTERING_BINDING_TRANSMITTANCE, d.transmittance, d.sampler)
            .storage(ATMOSPHERE_SINGLE_SCATTERING_BINDING_RAYLEIGH, d.rayleigh)
            .storage(ATMOSPHERE_SINGLE_SCATTERING_BINDING_MIE, d.mie)
            .dispatch(constants, groups(d.size.nu * d.size.mu_s, 8), groups(d.size.mu, 8), d.size.r);
      });
  return {data.rayleigh, data.mie};
}

}  // namespace skyglass::passes::atmosphere
