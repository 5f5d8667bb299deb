#include "passes/tonemap_node.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/context.hpp"
#include "engine/core/image.hpp"
#include "passes/render_target.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/bindings.hpp"
#include "shaders/shared/gpu_types.hpp"

namespace skyglass::passes {

TonemapNode::TonemapNode(core::Context& ctx)
    : layout_(ctx, "tonemap",
              {{TONEMAP_BINDING_HDR, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
               {TONEMAP_BINDING_EXPOSURE, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT}},
              sizeof(gpu::TonemapConstants), VK_SHADER_STAGE_FRAGMENT_BIT),
      nearest_(nearest_clamp_sampler(ctx)) {
  core::GraphicsPipelineDesc desc;
  desc.name = "tonemap";
  desc.vertex_shader = shaders::name(shaders::ShaderId::fullscreen_vert);
  desc.fragment_shader = shaders::name(shaders::ShaderId::tonemap_frag);
  desc.color_formats = {k_output_format};
  pipeline_ = core::Pipeline(ctx, layout_, desc);
}

rg::ImageHandle TonemapNode::add(rg::RenderGraph& graph, rg::ImageHandle hdr, rg::BufferHandle exposure,
                                 glm::vec3 channel_scale, uint32_t width, uint32_t height) const {
  struct Data {
    rg::ImageHandle hdr, ldr;
    rg::BufferHandle exposure;
    glm::vec3 channel_scale{1.0f};
    uint32_t width = 0, height = 0;
  };
  const Data& data = graph.add_pass<Data>(
      "tonemap", rg::PassType::Graphics,
      [&](rg::PassBuilder& b, Data& d) {
        d.channel_scale = channel_scale;
        d.exposure = b.read(exposure, rg::Access::StorageBufferRead, rg::Stage::Fragment);
        d.width = width;
        d.height = height;
        d.hdr = b.read(hdr, rg::Access::Sampled, rg::Stage::Fragment);
        d.ldr = b.write(b.create_image("ldr", rg::ImageDesc{width, height, 1, 1, 1, k_output_format}),
                        rg::Access::ColorAttachmentWrite);
      },
      [this](const Data& d, rg::PassContext& pc) {
        VkCommandBuffer cmd = pc.cmd();
        VkRenderingAttachmentInfo color = color_attachment(pc.image(d.ldr).view(), false);
        begin_fullscreen(cmd, std::span(&color, 1), d.width, d.height);
        pipeline_.bind(cmd);
        core::DescriptorWriter(layout_)
            .image(TONEMAP_BINDING_HDR, pc.image(d.hdr).view(), pc.layout(d.hdr), nearest_.handle())
            .buffer(TONEMAP_BINDING_EXPOSURE, pc.buffer(d.exposure).handle())
            .push(pc.context(), cmd, VK_PIPELINE_BIND_POINT_GRAPHICS);
        gpu::TonemapConstants constants{glm::vec4(d.channel_scale, 0.0f)};
        vkCmdPushConstants(cmd, layout_.handle(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(constants), &constants);
        vkCmdDraw(cmd, 3, 1, 0, 0);
        vkCmdEndRendering(cmd);
      });
  return data.ldr;
}

}  // namespace skyglass::passes
