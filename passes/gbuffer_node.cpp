#include "passes/gbuffer_node.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/context.hpp"
#include "engine/core/image.hpp"
#include "engine/scene/scene.hpp"
#include "passes/draw_constants.hpp"
#include "passes/render_target.hpp"
#include "passes/scene_vertex_input.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/gpu_types.hpp"

#include <array>
#include <cstddef>
#include <string>

namespace skyglass::passes {

GbufferNode::GbufferNode(core::Context& ctx)
    : ctx_(ctx),
      layout_(ctx, "gbuffer",
              {{SCENE_BINDING_CAMERA, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_VERTEX_BIT},
               // Materials: the vertex stage applies each slot's UV transform (common/material_uv.glsl).
               {SCENE_BINDING_MATERIALS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT},
               // One sampler per material texture slot (MATERIAL_SLOT_*), in slot order.
               {k_first_texture_binding + MATERIAL_SLOT_BASE_COLOR, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                VK_SHADER_STAGE_FRAGMENT_BIT},
               {k_first_texture_binding + MATERIAL_SLOT_METALLIC_ROUGHNESS, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                VK_SHADER_STAGE_FRAGMENT_BIT},
               {k_first_texture_binding + MATERIAL_SLOT_NORMAL, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                VK_SHADER_STAGE_FRAGMENT_BIT},
               {k_first_texture_binding + MATERIAL_SLOT_OCCLUSION, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                VK_SHADER_STAGE_FRAGMENT_BIT},
               {k_first_texture_binding + MATERIAL_SLOT_EMISSIVE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                VK_SHADER_STAGE_FRAGMENT_BIT}},
              sizeof(gpu::DrawConstants), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT) {
  pipeline(GbufferVariant{});  // the general variant: a bad shader fails at construction, not mid-frame
}

const core::Pipeline& GbufferNode::pipeline(const GbufferVariant& variant) const {
  const auto found = pipelines_.find(variant.key());
  if (found != pipelines_.end()) return found->second;
  core::GraphicsPipelineDesc desc;
  desc.name = "gbuffer.variant" + std::to_string(variant.key());
  set_scene_vertex_input(desc);
  desc.fragment_shader = shaders::name(shaders::ShaderId::gbuffer_frag);
  desc.fragment_constants = variant.constants();

  desc.depth_test = true;
  desc.depth_write = true;
  desc.depth_compare = VK_COMPARE_OP_LESS;
  desc.color_formats = {k_albedo_format, k_normal_format, k_material_format, k_emissive_format};
  desc.depth_format = k_depth_format;
  return pipelines_.emplace(variant.key(), core::Pipeline(ctx_, layout_, desc)).first->second;
}

GbufferOutputs GbufferNode::add(rg::RenderGraph& graph, const GbufferInputs& in) const {
  struct Data {
    GbufferInputs in;
    GbufferOutputs out;
  };
  const Data& data = graph.add_pass<Data>(
      "gbuffer", rg::PassType::Graphics,
      [&](rg::PassBuilder& b, Data& d) {
        d.in = in;
        const auto image = [&](VkFormat format) { return rg::ImageDesc{in.width, in.height, 1, 1, 1, format}; };
        d.out.depth = b.write(b.create_image("gbuffer.depth", image(k_depth_format)), rg::Access::DepthAttachmentWrite);
        d.out.albedo =
            b.write(b.create_image("gbuffer.albedo", image(k_albedo_format)), rg::Access::ColorAttachmentWrite);
        d.out.normal =
            b.write(b.create_image("gbuffer.normal", image(k_normal_format)), rg::Access::ColorAttachmentWrite);
        d.out.material =
            b.write(b.create_image("gbuffer.material", image(k_material_format)), rg::Access::ColorAttachmentWrite);
        d.out.emissive =
            b.write(b.create_image("gbuffer.emissive", image(k_emissive_format)), rg::Access::ColorAttachmentWrite);
        b.read(in.camera, rg::Access::UniformBuffer, rg::Stage::Vertex);
        b.read(in.vertices, rg::Access::VertexBuffer);
        b.read(in.indices, rg::Access::IndexBuffer);
        b.read(in.materials, rg::Access::StorageBufferRead, rg::Stage::Fragment);
      },
      [this](const Data& d, rg::PassContext& pc) {
        VkCommandBuffer cmd = pc.cmd();
        // Background keeps depth 1 and normal.a 0: the lighting pass treats it as sky.
        std::array colors{color_attachment(pc.image(d.out.albedo).view(), true),
                          color_attachment(pc.image(d.out.normal).view(), true),
                          color_attachment(pc.image(d.out.material).view(), true),
                          color_attachment(pc.image(d.out.emissive).view(), true)};
        VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        depth.imageView = pc.image(d.out.depth).view();
        depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
        depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        depth.clearValue.depthStencil = {1.0f, 0};

        VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
        rendering.renderArea = {{0, 0}, {d.in.width, d.in.height}};
        rendering.layerCount = 1;
        rendering.colorAttachmentCount = static_cast<uint32_t>(colors.size());
        rendering.pColorAttachments = colors.data();
        rendering.pDepthAttachment = &depth;
        vkCmdBeginRendering(cmd, &rendering);
        set_viewport(cmd, d.in.width, d.in.height);

        const VkBuffer vertex_buffer = pc.buffer(d.in.vertices).handle();
        const VkDeviceSize zero = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer, &zero);
        vkCmdBindIndexBuffer(cmd, pc.buffer(d.in.indices).handle(), 0, VK_INDEX_TYPE_UINT32);
        const VkBuffer camera = pc.buffer(d.in.camera).handle();
        const VkBuffer materials = pc.buffer(d.in.materials).handle();

        // Pushed descriptors stay bound until the next push: push only when a
        // draw's textures differ from the previous draw's (consecutive draws of
        // one model, e.g. the ground tiles or a forest, share them). Per-draw
        // cost is what bounds this pass on lavapipe.
        // The draws keep their order (equal depths: the first draw wins), so the
        // pipeline changes wherever the next draw's variant differs; pushed
        // descriptors and constants survive the change (one layout).
        const DrawItem* pushed = nullptr;
        const core::Pipeline* bound = nullptr;
        for (uint32_t draw_index = 0; draw_index < d.in.draws->items.size(); ++draw_index) {
          const DrawItem& item = d.in.draws->items[draw_index];
          const core::Pipeline& p = pipeline(d.in.material_variants ? GbufferVariant::of(item) : GbufferVariant{});
          if (bound != &p) {
            p.bind(cmd);
            bound = &p;
          }
          if (!pushed || pushed->texture_views != item.texture_views ||
              pushed->texture_samplers != item.texture_samplers) {
            core::DescriptorWriter writer(layout_);
            writer.buffer(SCENE_BINDING_CAMERA, camera).buffer(SCENE_BINDING_MATERIALS, materials);
            for (uint32_t slot = 0; slot < DrawItem::k_texture_slots; ++slot)
              writer.image(k_first_texture_binding + slot, item.texture_views[slot],
                           VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, item.texture_samplers[slot]);
            writer.push(pc.context(), cmd, VK_PIPELINE_BIND_POINT_GRAPHICS);
            pushed = &item;
          }
          record_scene_draw(cmd, layout_, item, draw_index);
        }
        vkCmdEndRendering(cmd);
      });
  return data.out;
}

}  // namespace skyglass::passes
