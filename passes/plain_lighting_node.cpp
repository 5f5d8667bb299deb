#include "passes/plain_lighting_node.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/context.hpp"
#include "engine/core/image.hpp"
#include "passes/render_target.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/bindings.hpp"

#include <array>
#include <stdexcept>
#include <vector>

namespace skyglass::passes {
namespace {

constexpr VkShaderStageFlags k_fragment = VK_SHADER_STAGE_FRAGMENT_BIT;
constexpr VkDescriptorType k_sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
// Plain lighting reads the sun and ambient of the environment's uniforms.
constexpr LightingInput k_inputs = LightingInput::Uniforms;

// OPAQUE_LIGHTING_BINDING_* (camera, G-buffer) and the plain environment's.
std::vector<core::DescriptorBinding> bindings() {
  std::vector<core::DescriptorBinding> b{
      {OPAQUE_LIGHTING_BINDING_CAMERA, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, k_fragment},
      {OPAQUE_LIGHTING_BINDING_ALBEDO, k_sampled, k_fragment},
      {OPAQUE_LIGHTING_BINDING_NORMAL, k_sampled, k_fragment},
      {OPAQUE_LIGHTING_BINDING_MATERIAL, k_sampled, k_fragment},
      {OPAQUE_LIGHTING_BINDING_DEPTH, k_sampled, k_fragment},
      {OPAQUE_LIGHTING_BINDING_EMISSIVE, k_sampled, k_fragment}};
  const std::vector<core::DescriptorBinding> env = LightingLayout{false, false, k_inputs}.bindings(k_fragment);
  b.insert(b.end(), env.begin(), env.end());
  return b;
}

}  // namespace

PlainLightingNode::PlainLightingNode(core::Context& ctx)
    : layout_(ctx, "deferred_lighting", bindings()), nearest_(nearest_clamp_sampler(ctx)) {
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
    GbufferOutputs gbuffer;
    LightingEnvironment env;
    rg::BufferHandle camera;
    FrameImages out;
    uint32_t width = 0, height = 0;
  };
  const Data& data = graph.add_pass<Data>(
      "lighting", rg::PassType::Graphics,
      [&](rg::PassBuilder& b, Data& d) {
        d.width = width;
        d.height = height;
        d.camera = b.read(camera, rg::Access::UniformBuffer, rg::Stage::Fragment);
        d.env = environment.read(b, k_inputs, rg::Stage::Fragment);
        d.gbuffer.albedo = b.read(gbuffer.albedo, rg::Access::Sampled, rg::Stage::Fragment);
        d.gbuffer.normal = b.read(gbuffer.normal, rg::Access::Sampled, rg::Stage::Fragment);
        d.gbuffer.material = b.read(gbuffer.material, rg::Access::Sampled, rg::Stage::Fragment);
        d.gbuffer.depth = b.read(gbuffer.depth, rg::Access::Sampled, rg::Stage::Fragment);
        d.gbuffer.emissive = b.read(gbuffer.emissive, rg::Access::Sampled, rg::Stage::Fragment);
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
        const VkSampler s = nearest_.handle();
        core::DescriptorWriter writer(layout_);
        writer.buffer(OPAQUE_LIGHTING_BINDING_CAMERA, pc.buffer(d.camera).handle())
            .image(OPAQUE_LIGHTING_BINDING_ALBEDO, pc.image(d.gbuffer.albedo).view(), pc.layout(d.gbuffer.albedo), s)
            .image(OPAQUE_LIGHTING_BINDING_NORMAL, pc.image(d.gbuffer.normal).view(), pc.layout(d.gbuffer.normal), s)
            .image(OPAQUE_LIGHTING_BINDING_MATERIAL, pc.image(d.gbuffer.material).view(), pc.layout(d.gbuffer.material),
                   s)
            .image(OPAQUE_LIGHTING_BINDING_DEPTH, pc.image(d.gbuffer.depth).view(), pc.layout(d.gbuffer.depth), s)
            .image(OPAQUE_LIGHTING_BINDING_EMISSIVE, pc.image(d.gbuffer.emissive).view(), pc.layout(d.gbuffer.emissive),
                   s);
        d.env.write(writer, pc, k_inputs);
        writer.push(pc.context(), cmd, VK_PIPELINE_BIND_POINT_GRAPHICS);
        vkCmdDraw(cmd, 3, 1, 0, 0);
        vkCmdEndRendering(cmd);
      });
  return data.out;
}

}  // namespace skyglass::passes
