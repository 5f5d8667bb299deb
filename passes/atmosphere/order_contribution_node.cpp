#include "passes/atmosphere/order_contribution_node.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/bindings.hpp"

#include <algorithm>
#include <cstring>

namespace skyglass::passes::atmosphere {

OrderContributionNode::OrderContributionNode(core::Context& ctx)
    : layout_(
          make_layout(ctx, "atmosphere.order_contribution",
                      {{ATMOSPHERE_ORDER_CONTRIBUTION_BINDING_DELTA, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                       {ATMOSPHERE_ORDER_CONTRIBUTION_BINDING_SCATTERING, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER},
                       {ATMOSPHERE_ORDER_CONTRIBUTION_BINDING_RESULT, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}})),
      pipeline_(ctx, layout_,
                core::ComputePipelineDesc{"atmosphere.order_contribution",
                                          shaders::name(shaders::ShaderId::atmosphere_order_contribution_comp)}) {}

void OrderContributionNode::add(rg::RenderGraph& graph, const NodeInputs& in, uint32_t order, rg::ImageHandle delta,
                                rg::ImageHandle scattering, rg::BufferHandle result) const {
  struct Data {
    rg::BufferHandle uniforms, result;
    rg::ImageHandle delta, scattering;
    VkSampler sampler = VK_NULL_HANDLE;
    atmo::ScatteringSize size;
    uint32_t mode = 0;
  };
  rg::BufferHandle current = result;
  for (uint32_t mode = 0; mode < 2; ++mode) {
    const Data& data = graph.add_pass<Data>(
        "atmosphere.order_contribution." + std::to_string(order) + (mode == 0 ? ".scale" : ""),
        rg::PassType::Compute,
        [&](rg::PassBuilder& b, Data& d) {
          d.uniforms = b.read(in.uniforms, rg::Access::UniformBuffer, rg::Stage::Compute);
          d.delta = b.read(delta, rg::Access::Sampled, rg::Stage::Compute);
          d.scattering = b.read(scattering, rg::Access::Sampled, rg::Stage::Compute);
          d.result = b.write(current, rg::Access::StorageBufferWrite, rg::Stage::Compute);
          d.sampler = in.linear;
          d.size = in.settings->scattering;
          d.mode = mode;
          b.set_side_effect();
        },
        [this](const Data& d, rg::PassContext& pc) {
          gpu::AtmospherePrecomputeConstants constants{};
          constants.target_size = size4(d.size);
          constants.params = {d.mode, 0u, 0u, 0u};
          NodeDispatch(pc, pipeline_, d.uniforms)
              .sampled(ATMOSPHERE_ORDER_CONTRIBUTION_BINDING_DELTA, d.delta, d.sampler)
              .sampled(ATMOSPHERE_ORDER_CONTRIBUTION_BINDING_SCATTERING, d.scattering, d.sampler)
              .buffer(ATMOSPHERE_ORDER_CONTRIBUTION_BINDING_RESULT, d.result)
              .dispatch(constants, groups(d.size.nu * d.size.mu_s, 8), groups(d.size.mu, 8), d.size.r);
        });
    current = data.result;
  }
}

double OrderContributionNode::contribution(const void* result_bytes) {
  float v[8];
  std::memcpy(v, result_bytes, sizeof v);
  return double(std::max({v[3], v[4], v[5]}));
}

}  // namespace skyglass::passes::atmosphere
