#include "passes/transparency/wboit_transparency.hpp"

#include "engine/core/image.hpp"
#include "passes/plain_lighting_node.hpp"
#include "passes/render_target.hpp"
#include "passes/transparency/composite_blend.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/bindings.hpp"

#include <array>

namespace skyglass::passes {
namespace {

VkPipelineColorBlendAttachmentState additive() {
  VkPipelineColorBlendAttachmentState s = core::blend_disabled();
  s.blendEnable = VK_TRUE;
  s.srcColorBlendFactor = s.dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
  s.srcAlphaBlendFactor = s.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
  return s;
}

// revealage *= 1 - alpha (the shader writes alpha into r).
VkPipelineColorBlendAttachmentState multiply_by_one_minus_source() {
  VkPipelineColorBlendAttachmentState s = core::blend_disabled();
  s.blendEnable = VK_TRUE;
  s.srcColorBlendFactor = s.srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO;
  s.dstColorBlendFactor = s.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_COLOR;
  s.colorWriteMask = VK_COLOR_COMPONENT_R_BIT;
  return s;
}

}  // namespace

WboitTransparency::WboitTransparency(core::Context& ctx)
    : geometry_(ctx, TransparentGeometryDesc{"transparency.wboit",
                                             {shaders::ShaderId::transparent_wboit_accumulate_plain_frag,
                                              shaders::ShaderId::transparent_wboit_accumulate_atmosphere_frag,
                                              shaders::ShaderId::transparent_wboit_accumulate_atmosphere_fast_frag},
                                             {k_accumulation_format, k_revealage_format},
                                             {additive(), multiply_by_one_minus_source()},
                                             {}}),
      composite_layout_(ctx, "transparency.wboit.composite",
                        {{WBOIT_COMPOSITE_BINDING_ACCUMULATION, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                          VK_SHADER_STAGE_FRAGMENT_BIT},
                         {WBOIT_COMPOSITE_BINDING_REVEALAGE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                          VK_SHADER_STAGE_FRAGMENT_BIT}}),
      nearest_(nearest_clamp_sampler(ctx)) {
  core::GraphicsPipelineDesc desc;
  desc.name = "transparency.wboit.composite";
  desc.vertex_shader = shaders::name(shaders::ShaderId::fullscreen_vert);
  desc.fragment_shader = shaders::name(shaders::ShaderId::transparent_wboit_composite_frag);
  desc.color_formats = {k_radiance_format};
  desc.blend = {blend_under_transmittance()};
  composite_ = core::Pipeline(ctx, composite_layout_, desc);
  stats_.technique = technique_name(Transparency::Wboit);
}

rg::ImageHandle WboitTransparency::add(rg::RenderGraph& graph, const TransparencyInputs& in) {
  struct Accumulate {
    TransparencyInputs in;
    std::vector<uint32_t> order;
    rg::ImageHandle accumulation, revealage;
  };
  const Accumulate& acc = graph.add_pass<Accumulate>(
      "transparency.wboit.accumulate", rg::PassType::Graphics,
      [&](rg::PassBuilder& b, Accumulate& d) {
        d.in = geometry_.declare(b, in);
        d.order = scene_order(*in.draws);
        const auto image = [&](VkFormat f) { return rg::ImageDesc{in.width, in.height, 1, 1, 1, f}; };
        d.accumulation = b.write(b.create_image("wboit.accumulation", image(k_accumulation_format)),
                                 rg::Access::ColorAttachmentWrite);
        d.revealage = b.write(b.create_image("wboit.revealage", image(k_revealage_format)),
                              rg::Access::ColorAttachmentWrite);
      },
      [this](const Accumulate& d, rg::PassContext& pc) {
        std::array colors{color_attachment(pc.image(d.accumulation).view(), true, {{0.0f, 0.0f, 0.0f, 0.0f}}),
                          color_attachment(pc.image(d.revealage).view(), true, {{1.0f, 1.0f, 1.0f, 1.0f}})};
        geometry_.draw(pc, d.in, colors, d.order, {});
      });

  struct Composite {
    rg::ImageHandle accumulation, revealage, radiance;
    uint32_t width = 0, height = 0;
  };
  const Composite& comp = graph.add_pass<Composite>(
      "transparency.wboit.composite", rg::PassType::Graphics,
      [&](rg::PassBuilder& b, Composite& d) {
        d.width = in.width;
        d.height = in.height;
        d.accumulation = b.read(acc.accumulation, rg::Access::Sampled, rg::Stage::Fragment);
        d.revealage = b.read(acc.revealage, rg::Access::Sampled, rg::Stage::Fragment);
        d.radiance = b.write(in.radiance, rg::Access::ColorAttachmentBlend);
      },
      [this](const Composite& d, rg::PassContext& pc) {
        VkCommandBuffer cmd = pc.cmd();
        std::array colors{blend_attachment(pc.image(d.radiance).view())};
        begin_fullscreen(cmd, colors, d.width, d.height);
        composite_.bind(cmd);
        core::DescriptorWriter(composite_layout_)
            .image(WBOIT_COMPOSITE_BINDING_ACCUMULATION, pc.image(d.accumulation).view(), pc.layout(d.accumulation),
                   nearest_.handle())
            .image(WBOIT_COMPOSITE_BINDING_REVEALAGE, pc.image(d.revealage).view(), pc.layout(d.revealage),
                   nearest_.handle())
            .push(pc.context(), cmd, VK_PIPELINE_BIND_POINT_GRAPHICS);
        vkCmdDraw(cmd, 3, 1, 0, 0);
        vkCmdEndRendering(cmd);
      });
  return comp.radiance;
}

}  // namespace skyglass::passes
