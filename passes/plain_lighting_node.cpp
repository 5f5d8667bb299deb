#include "passes/plain_lighting_node.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/context.hpp"
#include "engine/core/image.hpp"
#include "passes/opaque_lighting_inputs.hpp"
#include "passes/render_target.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/bindings.hpp"

#include <array>
#include <stdexcept>
#include <vector>

namespace skyglass::passes {
namespace {

// Plain lighting reads the sun and ambient of the environment's uniforms.
constexpr LightingInput k_inputs = LightingInput::Uniforms | LightingInput::Shadow;

}  // namespace

PlainLightingNode::PlainLightingNode(core::Context& ctx)
    : layout_(ctx, "deferred_lighting", opaque_lighting_bindings(LightingLayout{false, false, k_inputs})), nearest_(nearest_clamp_sampler(ctx)) {
  core::GraphicsPipelineDesc desc;
  desc.name = "deferred_lighting";
  desc.vertex_shader = shaders::name(shaders::ShaderId::fullscreen_vert);
  desc.fragment_shader = shaders::name(shaders::ShaderId::deferred_lighting_frag);
  desc.color_formats = {k_radiance_format, k_distance_format};
  pipeline_ = core::Pipeline(ctx, layout_, desc);
}

FrameImages PlainLightingNode::add(rg::RenderGraph& graph, const GbufferOutputs& gbuffer, rg::BufferHandle camera,
                                   const LightingEnvironment& environment, uint32_t width, uint32_t height) const {
  if (environment.atmosphere)
    throw std::invalid_argument("PlainLightingNode::add: the lighting environment has the atmosphere");
  struct Data {
    OpaqueLightingInputs in;
    LightingEnvironment env;
    FrameImages out;
    uint32_t width = 0, height = 0;
  };
  const Data& data = graph.add_pass<Data>(
      "lighting", rg::PassType::Graphics,
      [&](rg::PassBuilder& b, Data& d) {
        d.width = width;
        d.height = height;
        d.in = read_opaque_lighting_inputs(b, camera, gbuffer);
        d.env = environment.read(b, k_inputs, rg::Stage::Fragment);
        const auto image = [&](VkFormat f) { return rg::ImageDesc{width, height, 1, 1, 1, f}; };
        d.out.radiance = b.write(b.create_image("hdr", image(k_radiance_format)), rg::Access::ColorAttachmentWrite);
        d.out.distance =
            b.write(b.create_image("distance", image(k_distance_format)), rg::Access::ColorAttachmentWrite);
      },
      [this](const Data& d, rg::PassContext& pc) {
        VkCommandBuffer cmd = pc.cmd();
        std::array colors{color_attachment(pc.image(d.out.radiance).view(), false),
                          color_attachment(pc.image(d.out.distance).view(), false)};
        begin_fullscreen(cmd, colors, d.width, d.height);
        pipeline_.bind(cmd);
        core::DescriptorWriter writer(layout_);
        write_opaque_lighting_inputs(writer, pc, d.in, nearest_.handle());
        d.env.write(writer, pc, k_inputs);
        writer.push(pc.context(), cmd, VK_PIPELINE_BIND_POINT_GRAPHICS);
        vkCmdDraw(cmd, 3, 1, 0, 0);
        vkCmdEndRendering(cmd);
      });
  return data.out;
}

}  // namespace skyglass::passes
