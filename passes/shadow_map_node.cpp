#include "passes/shadow_map_node.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "passes/draw_constants.hpp"
#include "passes/scene_vertex_input.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/bindings.hpp"

#include <string>
#include <vector>

namespace skyglass::passes {
namespace {

core::Pipeline caster_pipeline(core::Context& ctx, const core::PipelineLayout& layout, bool alpha_test) {
  core::GraphicsPipelineDesc desc;
  desc.name = alpha_test ? "shadow.caster.mask" : "shadow.caster";
  set_scene_vertex_input(desc);
  desc.vertex_shader = shaders::name(shaders::ShaderId::shadow_caster_vert);
  // The casters need no normal (location 1) or tangent (4): leave them unbound.
  std::erase_if(desc.vertex_attributes,
                [](const VkVertexInputAttributeDescription& a) { return a.location == 1 || a.location == 4; });
  desc.fragment_shader = shaders::name(shaders::ShaderId::shadow_caster_frag);
  desc.fragment_constants = {alpha_test ? 1u : 0u};
  desc.depth_test = true;
  desc.depth_write = true;
  desc.depth_compare = VK_COMPARE_OP_LESS;
  desc.depth_format = ShadowMapNode::k_format;
  return core::Pipeline(ctx, layout, desc);
}

}  // namespace

ShadowMapNode::ShadowMapNode(core::Context& ctx)
    : layout_(
          ctx, "shadow.caster",
          {{SHADOW_CASTER_BINDING_SHADOW, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},
           {SHADOW_CASTER_BINDING_MATERIALS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
            VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT},
           {SHADOW_CASTER_BINDING_BASE_COLOR, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}},
          sizeof(gpu::DrawConstants), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT),
      opaque_(caster_pipeline(ctx, layout_, false)),
      masked_(caster_pipeline(ctx, layout_, true)) {}

rg::ImageHandle ShadowMapNode::add(rg::RenderGraph& graph, const ShadowMapInputs& in) const {
  const ShadowCascades& cascades = *in.cascades;
  if (cascades.drawn_count() == 0) return {};
  const uint32_t count = uint32_t(cascades.uniforms.params.x);
  rg::ImageHandle atlas;
  bool first = true;
  for (uint32_t c = 0; c < count; ++c) {
    if (!cascades.drawn[c]) continue;
    struct Data {
      ShadowMapInputs in;
      rg::ImageHandle atlas;
      uint32_t cascade = 0;
      bool clear = false;
    };
    const Data& data = graph.add_pass<Data>(
        "shadow.cascade" + std::to_string(c), rg::PassType::Graphics,
        [&](rg::PassBuilder& b, Data& d) {
          d.in = in;
          d.cascade = c;
          d.clear = first;
          if (first)
            atlas =
                b.create_image("shadow.atlas", rg::ImageDesc{in.resolution * count, in.resolution, 1, 1, 1, k_format});
          d.atlas = b.write(atlas, rg::Access::DepthAttachmentWrite);
          b.read(in.shadow, rg::Access::UniformBuffer, rg::Stage::Vertex);
          b.read(in.vertices, rg::Access::VertexBuffer);
          b.read(in.indices, rg::Access::IndexBuffer);
          b.read(in.materials, rg::Access::StorageBufferRead, rg::Stage::Vertex | rg::Stage::Fragment);
        },
        [this](const Data& d, rg::PassContext& pc) {
          VkCommandBuffer cmd = pc.cmd();
          const uint32_t res = d.in.resolution;
          VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
          depth.imageView = pc.image(d.atlas).view();
          depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
          // The first cascade clears the whole atlas (far = lit where nothing casts).
          depth.loadOp = d.clear ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
          depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
          depth.clearValue.depthStencil = {1.0f, 0};
          const uint32_t columns = uint32_t(d.in.cascades->uniforms.params.x);
          VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
          rendering.renderArea =
              d.clear ? VkRect2D{{0, 0}, {res * columns, res}} : VkRect2D{{int32_t(res * d.cascade), 0}, {res, res}};
          rendering.layerCount = 1;
          rendering.pDepthAttachment = &depth;
          vkCmdBeginRendering(cmd, &rendering);
          const VkViewport viewport{float(res * d.cascade), 0.0f, float(res), float(res), 0.0f, 1.0f};
          const VkRect2D scissor{{int32_t(res * d.cascade), 0}, {res, res}};
          vkCmdSetViewport(cmd, 0, 1, &viewport);
          vkCmdSetScissor(cmd, 0, 1, &scissor);

          const VkBuffer vertex_buffer = pc.buffer(d.in.vertices).handle();
          const VkDeviceSize zero = 0;
          vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer, &zero);
          vkCmdBindIndexBuffer(cmd, pc.buffer(d.in.indices).handle(), 0, VK_INDEX_TYPE_UINT32);
          const VkBuffer shadow = pc.buffer(d.in.shadow).handle();
          const VkBuffer materials = pc.buffer(d.in.materials).handle();
          const DrawItem* pushed = nullptr;
          const core::Pipeline* bound = nullptr;
          const std::vector<DrawItem>& items = d.in.casters->items;
          for (uint32_t i = 0; i < items.size(); ++i) {
            const DrawItem& item = items[i];
            if (!caster_in_cascade(*d.in.cascades, d.cascade, item.world_bounds)) continue;
            const core::Pipeline& p = item.alpha_test ? masked_ : opaque_;
            if (bound != &p) {
              p.bind(cmd);
              bound = &p;
            }
            const uint32_t base = 0;  // MATERIAL_SLOT_BASE_COLOR
            if (!pushed || pushed->texture_views[base] != item.texture_views[base] ||
                pushed->texture_samplers[base] != item.texture_samplers[base]) {
              core::DescriptorWriter writer(layout_);
              writer.buffer(SHADOW_CASTER_BINDING_SHADOW, shadow)
                  .buffer(SHADOW_CASTER_BINDING_MATERIALS, materials)
                  .image(SHADOW_CASTER_BINDING_BASE_COLOR, item.texture_views[base],
                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, item.texture_samplers[base]);
              writer.push(pc.context(), cmd, VK_PIPELINE_BIND_POINT_GRAPHICS);
              pushed = &item;
            }
            const gpu::DrawConstants constants = draw_constants(item, i, d.cascade);
            vkCmdPushConstants(cmd, layout_.handle(), layout_.push_constant_stages(), 0, sizeof(constants), &constants);
            // Both faces cast: a single-sided wall blocks the sun from either side.
            vkCmdSetCullMode(cmd, VK_CULL_MODE_NONE);
            vkCmdSetFrontFace(cmd, VK_FRONT_FACE_COUNTER_CLOCKWISE);
            vkCmdDrawIndexed(cmd, item.index_count, 1, item.first_index, item.vertex_offset, 0);
          }
          vkCmdEndRendering(cmd);
        });
    atlas = data.atlas;
    first = false;
  }
  return atlas;
}

}  // namespace skyglass::passes
