#include "passes/exposure_node.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/context.hpp"
#include "engine/core/image.hpp"
#include "passes/render_target.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/bindings.hpp"
#include "shaders/shared/gpu_types.hpp"

namespace skyglass::passes {

ExposureNode::ExposureNode(core::Context& ctx)
    : layout_(ctx, "exposure",
              {{EXPOSURE_BINDING_HDR, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
               {EXPOSURE_BINDING_EXPOSURE, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}},
              sizeof(gpu::ExposureConstants), VK_SHADER_STAGE_COMPUTE_BIT),
      nearest_(nearest_clamp_sampler(ctx)) {
  pipeline_ = core::Pipeline(ctx, layout_,
                             core::ComputePipelineDesc{"exposure", shaders::name(shaders::ShaderId::exposure_comp)});
}

rg::BufferHandle ExposureNode::add(rg::RenderGraph& graph, rg::ImageHandle hdr, const ExposureSettings& s) const {
  struct Data {
    rg::ImageHandle hdr;
    rg::BufferHandle exposure;
    gpu::ExposureConstants constants{};
  };
  const Data& data = graph.add_pass<Data>(
      "exposure", rg::PassType::Compute,
      [&](rg::PassBuilder& b, Data& d) {
        const bool automatic = s.mode == ExposureMode::Auto;
        d.constants.params = glm::vec4(automatic ? 1.0f : 0.0f, s.value, s.compensation_ev,
                                       s.mode == ExposureMode::Multiplier ? 1.0f : 0.0f);
        d.constants.channel_scale = glm::vec4(s.channel_scale, 0.0f);
        d.hdr = b.read(hdr, rg::Access::Sampled, rg::Stage::Compute);
        d.exposure = b.write(b.create_buffer("exposure", rg::BufferDesc{16}), rg::Access::StorageBufferWrite,
                             rg::Stage::Compute);
      },
      [this](const Data& d, rg::PassContext& pc) {
        VkCommandBuffer cmd = pc.cmd();
        pipeline_.bind(cmd);
        core::DescriptorWriter(layout_)
            .image(EXPOSURE_BINDING_HDR, pc.image(d.hdr).view(), pc.layout(d.hdr), nearest_.handle())
            .buffer(EXPOSURE_BINDING_EXPOSURE, pc.buffer(d.exposure).handle())
            .push(pc.context(), cmd, VK_PIPELINE_BIND_POINT_COMPUTE);
        vkCmdPushConstants(cmd, layout_.handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(d.constants), &d.constants);
        vkCmdDispatch(cmd, 1, 1, 1);
      });
  return data.exposure;
}

}  // namespace skyglass::passes
