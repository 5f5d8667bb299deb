#include "passes/atmospheric_lighting_node.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/context.hpp"
#include "engine/core/image.hpp"
#include "passes/atmosphere/frame_blocks.hpp"
#include "passes/opaque_lighting_inputs.hpp"
#include "passes/render_target.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/bindings.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace skyglass::passes {
namespace {

using shaders::ShaderId;

// Every input of the lighting environment; the fast sky path's tables are
// present only in the fast layout.
constexpr LightingInput k_inputs = LightingInput::Uniforms | LightingInput::Transmittance | LightingInput::Scattering |
                                   LightingInput::Irradiance | LightingInput::SkyView | LightingInput::AerialFroxels |
                                   LightingInput::Shadow;

// One lighting pipeline. The split draws (`compare` other than ALWAYS) test a
// fragment depth of 1 (the viewport's depth range is [1, 1]) against the G-buffer
// depth without writing it: LESS_OR_EQUAL passes where nothing was drawn (depth 1,
// the shaders' `depth >= 1`), GREATER everywhere else, so every pixel is shaded by
// exactly one of the two draws.
core::Pipeline pipeline(core::Context& ctx, const core::PipelineLayout& layout, const std::string& name,
                        ShaderId fragment_shader, VkCompareOp compare) {
  core::GraphicsPipelineDesc desc;
  desc.name = name;
  desc.vertex_shader = shaders::name(ShaderId::fullscreen_vert);
  desc.fragment_shader = shaders::name(fragment_shader);
  desc.color_formats = {k_radiance_format, k_distance_format};
  if (compare != VK_COMPARE_OP_ALWAYS) {
    desc.depth_test = true;
    desc.depth_write = false;
    desc.depth_compare = compare;
    desc.depth_format = GbufferNode::k_depth_format;
  }
  return core::Pipeline(ctx, layout, desc);
}

}  // namespace

AtmosphericLightingNode::AtmosphericLightingNode(core::Context& ctx)
    : layout_(ctx, "atmospheric_lighting", opaque_lighting_bindings(LightingLayout{true, false, k_inputs})),
      fast_layout_(ctx, "atmospheric_lighting.fast", opaque_lighting_bindings(LightingLayout{true, true, k_inputs})),
      nearest_(nearest_clamp_sampler(ctx)) {
  constexpr VkCompareOp k_background = VK_COMPARE_OP_LESS_OR_EQUAL, k_surfaces = VK_COMPARE_OP_GREATER;
  full_.single =
      pipeline(ctx, layout_, "atmospheric_lighting", ShaderId::atmospheric_lighting_full_frag, VK_COMPARE_OP_ALWAYS);
  // The full path's background draw runs the one-draw shader: with the surface side
  // folded away, 12 of 57,600 horizon pixels of the village changed by up to 1 %
  // (the near-horizon table lookups amplify last-bit differences of the ray), and
  // that side is cheap next to the eight 3D samples a background pixel still reads.
  full_.background =
      pipeline(ctx, layout_, "atmospheric_lighting.background", ShaderId::atmospheric_lighting_full_frag, k_background);
  full_.surfaces = pipeline(ctx, layout_, "atmospheric_lighting.surfaces",
                            ShaderId::atmospheric_lighting_full_surfaces_frag, k_surfaces);
  fast_.single = pipeline(ctx, fast_layout_, "atmospheric_lighting.fast", ShaderId::atmospheric_lighting_fast_frag,
                          VK_COMPARE_OP_ALWAYS);
  fast_.background = pipeline(ctx, fast_layout_, "atmospheric_lighting.fast.background",
                              ShaderId::atmospheric_lighting_fast_background_frag, k_background);
  fast_.surfaces = pipeline(ctx, fast_layout_, "atmospheric_lighting.fast.surfaces",
                            ShaderId::atmospheric_lighting_fast_surfaces_frag, k_surfaces);
}

FrameImages AtmosphericLightingNode::add(rg::RenderGraph& graph, const GbufferOutputs& gbuffer, rg::BufferHandle camera,
                                         const LightingEnvironment& environment, uint32_t width, uint32_t height,
                                         bool split_lighting) const {
  if (!environment.atmosphere)
    throw std::invalid_argument("AtmosphericLightingNode::add: the lighting environment has no atmosphere");
  struct Data {
    OpaqueLightingInputs in;
    LightingEnvironment env;
    FrameImages out;
    uint32_t width = 0, height = 0;
    bool split_lighting = false;
  };
  const Data& data = graph.add_pass<Data>(
      "lighting", rg::PassType::Graphics,
      [&](rg::PassBuilder& b, Data& d) {
        d.width = width;
        d.height = height;
        d.in = read_opaque_lighting_inputs(b, camera, gbuffer);
        d.env = environment.read(b, k_inputs, rg::Stage::Fragment);
        // Split: the same depth is also the draws' read-only depth attachment; both
        // accesses share DEPTH_READ_ONLY_OPTIMAL, so the compiler merges them.
        d.split_lighting = split_lighting;
        if (d.split_lighting) b.read(gbuffer.depth, rg::Access::DepthAttachmentRead);
        const auto image = [&](VkFormat f) { return rg::ImageDesc{width, height, 1, 1, 1, f}; };
        d.out.radiance = b.write(b.create_image("hdr", image(k_radiance_format)), rg::Access::ColorAttachmentWrite);
        d.out.distance =
            b.write(b.create_image("distance", image(k_distance_format)), rg::Access::ColorAttachmentWrite);
      },
      [this](const Data& d, rg::PassContext& pc) {
        VkCommandBuffer cmd = pc.cmd();
        std::array colors{color_attachment(pc.image(d.out.radiance).view(), false),
                          color_attachment(pc.image(d.out.distance).view(), false)};
        const bool use_fast = d.env.fast();
        const PathPipelines& path = use_fast ? fast_ : full_;
        if (d.split_lighting) {
          VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
          depth.imageView = pc.image(d.in.gbuffer.depth).view();
          depth.imageLayout = pc.layout(d.in.gbuffer.depth);
          depth.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
          depth.storeOp = VK_ATTACHMENT_STORE_OP_NONE;  // read only: the G-buffer's depth stays as it is
          begin_fullscreen(cmd, colors, d.width, d.height, &depth);
          // Every fragment of the full-screen triangle at depth 1 (see pipeline()).
          const VkViewport far_plane{0.0f, 0.0f, float(d.width), float(d.height), 1.0f, 1.0f};
          vkCmdSetViewport(cmd, 0, 1, &far_plane);
        } else {
          begin_fullscreen(cmd, colors, d.width, d.height);
        }
        (d.split_lighting ? path.surfaces : path.single).bind(cmd);
        core::DescriptorWriter writer(use_fast ? fast_layout_ : layout_);
        write_opaque_lighting_inputs(writer, pc, d.in, nearest_.handle());
        d.env.write(writer, pc, k_inputs);
        writer.push(pc.context(), cmd, VK_PIPELINE_BIND_POINT_GRAPHICS);
        vkCmdDraw(cmd, 3, 1, 0, 0);
        if (d.split_lighting) {
          // Same layout, so the pushed descriptors stay bound.
          path.background.bind(cmd);
          vkCmdDraw(cmd, 3, 1, 0, 0);
        }
        vkCmdEndRendering(cmd);
      });
  return data.out;
}

}  // namespace skyglass::passes
