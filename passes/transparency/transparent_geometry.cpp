#include "passes/transparency/transparent_geometry.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/context.hpp"
#include "engine/core/image.hpp"
#include "passes/atmosphere/frame_blocks.hpp"
#include "passes/draw_constants.hpp"
#include "passes/gbuffer_node.hpp"
#include "passes/render_target.hpp"
#include "passes/scene_vertex_input.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shared/gpu_types.hpp"

#include <numeric>

namespace skyglass::passes {
namespace {

constexpr VkShaderStageFlags k_fragment = VK_SHADER_STAGE_FRAGMENT_BIT;

// What a transparent surface reads of the environment: aerial perspective from
// the froxels on the fast sky path, else from the scattering tables.
LightingInput inputs(bool fast) {
  return LightingInput::Uniforms | LightingInput::Shadow | LightingInput::Transmittance | LightingInput::Irradiance |
         (fast ? LightingInput::AerialFroxels : LightingInput::Scattering);
}

// SCENE_BINDING_* (camera, materials, textures), the environment's, then the technique's own.
std::vector<core::DescriptorBinding> bindings(const LightingLayout& lighting,
                                              const std::vector<core::DescriptorBinding>& extra) {
  constexpr VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  std::vector<core::DescriptorBinding> b{
      {SCENE_BINDING_CAMERA, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_VERTEX_BIT | k_fragment},
      // UV transforms in the vertex stage
      {SCENE_BINDING_MATERIALS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT | k_fragment}};
  for (uint32_t slot = 0; slot < DrawItem::k_texture_slots; ++slot)
    b.push_back({SCENE_BINDING_TEXTURES + slot, sampled, k_fragment});
  const std::vector<core::DescriptorBinding> env = lighting.bindings(k_fragment);
  b.insert(b.end(), env.begin(), env.end());
  b.insert(b.end(), extra.begin(), extra.end());
  return b;
}

core::PipelineLayout layout(core::Context& ctx, const TransparentGeometryDesc& desc, const char* variant,
                            bool atmosphere, bool fast) {
  return core::PipelineLayout(ctx, desc.name + "." + variant,
                              bindings(LightingLayout{atmosphere, fast, inputs(fast)}, desc.extra_bindings),
                              sizeof(gpu::DrawConstants), VK_SHADER_STAGE_VERTEX_BIT | k_fragment);
}

core::Pipeline make_pipeline(core::Context& ctx, const core::PipelineLayout& layout, const TransparentGeometryDesc& d,
                             const char* variant, shaders::ShaderId fragment_shader) {
  core::GraphicsPipelineDesc desc;
  desc.name = d.name + "." + variant;
  set_scene_vertex_input(desc);
  desc.fragment_shader = shaders::name(fragment_shader);
  desc.depth_test = true;
  desc.depth_write = d.depth_write;
  // Strictly in front of the opaque surface, as the G-buffer's own LESS test.
  desc.depth_compare = VK_COMPARE_OP_LESS;
  desc.depth_format = GbufferNode::k_depth_format;
  desc.color_formats = d.color_formats;
  desc.blend = d.blend;
  return core::Pipeline(ctx, layout, desc);
}

}  // namespace

TransparentGeometry::TransparentGeometry(core::Context& ctx, const TransparentGeometryDesc& desc)
    : depth_write_(desc.depth_write),
      plain_layout_(layout(ctx, desc, "plain", false, false)),
      atmosphere_layout_(layout(ctx, desc, "atmosphere", true, false)),
      atmosphere_fast_layout_(layout(ctx, desc, "atmosphere_fast", true, true)),
      plain_(make_pipeline(ctx, plain_layout_, desc, "plain", desc.fragment_shaders.plain)),
      atmosphere_(make_pipeline(ctx, atmosphere_layout_, desc, "atmosphere", desc.fragment_shaders.atmosphere)),
      atmosphere_fast_(make_pipeline(ctx, atmosphere_fast_layout_, desc, "atmosphere_fast",
                                     desc.fragment_shaders.atmosphere_fast)) {}

TransparencyInputs TransparentGeometry::declare(rg::PassBuilder& b, const TransparencyInputs& in) const {
  TransparencyInputs d = in;
  d.camera = b.read(in.camera, rg::Access::UniformBuffer, rg::Stage::Vertex | rg::Stage::Fragment);
  d.vertices = b.read(in.vertices, rg::Access::VertexBuffer);
  d.indices = b.read(in.indices, rg::Access::IndexBuffer);
  d.materials = b.read(in.materials, rg::Access::StorageBufferRead, rg::Stage::Fragment);
  d.lighting = in.lighting.read(b, inputs(in.lighting.fast()), rg::Stage::Fragment);
  d.depth = depth_write_ ? b.write(in.depth, rg::Access::DepthAttachmentWrite)
                         : b.read(in.depth, rg::Access::DepthAttachmentRead);
  return d;
}

void TransparentGeometry::draw(rg::PassContext& pc, const TransparencyInputs& in,
                               std::span<const VkRenderingAttachmentInfo> colors, std::span<const uint32_t> order,
                               const std::function<void(core::DescriptorWriter&)>& extra,
                               std::span<const uint32_t> draw_words) const {
  VkCommandBuffer cmd = pc.cmd();
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = pc.image(in.depth).view();
  depth.imageLayout = pc.layout(in.depth);
  depth.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  // Read only: nothing to store (a technique's own depth keeps what it wrote).
  depth.storeOp = depth_write_ ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_NONE;
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, {in.width, in.height}};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = static_cast<uint32_t>(colors.size());
  rendering.pColorAttachments = colors.data();
  rendering.pDepthAttachment = &depth;
  vkCmdBeginRendering(cmd, &rendering);
  set_viewport(cmd, in.width, in.height);

  const bool fast = in.lighting.fast();
  const core::Pipeline& pipeline = !in.lighting.atmosphere ? plain_ : fast ? atmosphere_fast_ : atmosphere_;
  const core::PipelineLayout& layout = !in.lighting.atmosphere ? plain_layout_
                                       : fast                  ? atmosphere_fast_layout_
                                                               : atmosphere_layout_;
  pipeline.bind(cmd);
  const VkBuffer vertex_buffer = pc.buffer(in.vertices).handle();
  const VkDeviceSize zero = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer, &zero);
  vkCmdBindIndexBuffer(cmd, pc.buffer(in.indices).handle(), 0, VK_INDEX_TYPE_UINT32);

  for (const uint32_t index : order) {
    const DrawItem& item = in.draws->items.at(index);
    core::DescriptorWriter writer(layout);
    writer.buffer(SCENE_BINDING_CAMERA, pc.buffer(in.camera).handle())
        .buffer(SCENE_BINDING_MATERIALS, pc.buffer(in.materials).handle());
    for (uint32_t slot = 0; slot < DrawItem::k_texture_slots; ++slot)
      writer.image(SCENE_BINDING_TEXTURES + slot, item.texture_views[slot], VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                   item.texture_samplers[slot]);
    in.lighting.write(writer, pc, inputs(fast));
    if (extra) extra(writer);
    writer.push(pc.context(), cmd, VK_PIPELINE_BIND_POINT_GRAPHICS);

    record_scene_draw(cmd, layout, item, index, draw_words.empty() ? 0u : draw_words[index]);
  }
  vkCmdEndRendering(cmd);
}

std::vector<uint32_t> scene_order(const DrawList& draws) {
  std::vector<uint32_t> order(draws.items.size());
  std::iota(order.begin(), order.end(), 0u);
  return order;
}

}  // namespace skyglass::passes
