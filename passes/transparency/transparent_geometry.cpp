#include "passes/transparency/transparent_geometry.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/context.hpp"
#include "engine/core/image.hpp"
#include "passes/atmosphere/frame_blocks.hpp"
#include "passes/gbuffer_pass.hpp"
#include "passes/draw_constants.hpp"
#include "passes/render_target.hpp"
#include "passes/scene_vertex_input.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shared/gpu_types.hpp"

#include <numeric>

namespace skyglass::passes {
namespace {

constexpr VkShaderStageFlags k_fragment = VK_SHADER_STAGE_FRAGMENT_BIT;

std::vector<core::DescriptorBinding> bindings(bool atmosphere, const std::vector<core::DescriptorBinding>& extra) {
  constexpr VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  std::vector<core::DescriptorBinding> b{
      {SCENE_BINDING_CAMERA, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_VERTEX_BIT | k_fragment},
      // UV transforms in the vertex stage
      {SCENE_BINDING_MATERIALS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT | k_fragment}};
  for (uint32_t slot = 0; slot < DrawItem::k_texture_slots; ++slot)
    b.push_back({SCENE_BINDING_TEXTURES + slot, sampled, k_fragment});
  b.push_back({TRANSPARENT_BINDING_LIGHTING,
               atmosphere ? k_atmosphere_frame_block_descriptor : VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, k_fragment});
  if (atmosphere) {
    // The fast sky path binds the froxels at the scattering tables' bindings.
    static_assert(TRANSPARENT_BINDING_AERIAL_INSCATTER == TRANSPARENT_BINDING_SCATTERING &&
                  TRANSPARENT_BINDING_AERIAL_TRANSMITTANCE == TRANSPARENT_BINDING_SINGLE_MIE);
    b.push_back({TRANSPARENT_BINDING_ATMOSPHERE, k_atmosphere_frame_block_descriptor, k_fragment});
    b.push_back({TRANSPARENT_BINDING_TRANSMITTANCE, sampled, k_fragment});
    b.push_back({TRANSPARENT_BINDING_SCATTERING, sampled, k_fragment});
    b.push_back({TRANSPARENT_BINDING_SINGLE_MIE, sampled, k_fragment});
    b.push_back({TRANSPARENT_BINDING_IRRADIANCE, sampled, k_fragment});
  }
  b.insert(b.end(), extra.begin(), extra.end());
  return b;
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
  desc.depth_format = GbufferPass::k_depth_format;
  desc.color_formats = d.color_formats;
  desc.blend = d.blend;
  return core::Pipeline(ctx, layout, desc);
}

}  // namespace

TransparentGeometry::TransparentGeometry(core::Context& ctx, const TransparentGeometryDesc& desc)
    : depth_write_(desc.depth_write),
      plain_layout_(ctx, desc.name + ".plain", bindings(false, desc.extra_bindings), sizeof(gpu::DrawConstants),
                    VK_SHADER_STAGE_VERTEX_BIT | k_fragment),
      atmosphere_layout_(ctx, desc.name + ".atmosphere", bindings(true, desc.extra_bindings),
                         sizeof(gpu::DrawConstants), VK_SHADER_STAGE_VERTEX_BIT | k_fragment),
      plain_(make_pipeline(ctx, plain_layout_, desc, "plain", desc.fragment_shaders.plain)),
      atmosphere_(make_pipeline(ctx, atmosphere_layout_, desc, "atmosphere", desc.fragment_shaders.atmosphere)),
      atmosphere_fast_(
          make_pipeline(ctx, atmosphere_layout_, desc, "atmosphere_fast", desc.fragment_shaders.atmosphere_fast)) {}

TransparencyInputs TransparentGeometry::declare(rg::PassBuilder& b, const TransparencyInputs& in) const {
  TransparencyInputs d = in;
  d.camera = b.read(in.camera, rg::Access::UniformBuffer, rg::Stage::Vertex | rg::Stage::Fragment);
  d.vertices = b.read(in.vertices, rg::Access::VertexBuffer);
  d.indices = b.read(in.indices, rg::Access::IndexBuffer);
  d.materials = b.read(in.materials, rg::Access::StorageBufferRead, rg::Stage::Fragment);
  // Aerial perspective: from the froxels on the fast path, else from the scattering tables.
  const LightingInput aerial = in.lighting.fast() ? LightingInput::AerialFroxels : LightingInput::Scattering;
  d.lighting = in.lighting.read(
      b, LightingInput::Uniforms | LightingInput::Transmittance | LightingInput::Irradiance | aerial,
      rg::Stage::Fragment);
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
  const core::PipelineLayout& layout = in.lighting.atmosphere ? atmosphere_layout_ : plain_layout_;
  pipeline.bind(cmd);
  const VkBuffer vertex_buffer = pc.buffer(in.vertices).handle();
  const VkDeviceSize zero = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer, &zero);
  vkCmdBindIndexBuffer(cmd, pc.buffer(in.indices).handle(), 0, VK_INDEX_TYPE_UINT32);

  for (const uint32_t index : order) {
    const DrawItem& item = in.draws->items.at(index);
    core::DescriptorWriter writer(layout);
    writer.buffer(SCENE_BINDING_CAMERA, pc.buffer(in.camera).handle())
        .buffer(SCENE_BINDING_MATERIALS, pc.buffer(in.materials).handle())
        .buffer(TRANSPARENT_BINDING_LIGHTING, pc.buffer(in.lighting.uniforms).handle());
    for (uint32_t slot = 0; slot < DrawItem::k_texture_slots; ++slot)
      writer.image(SCENE_BINDING_TEXTURES + slot, item.texture_views[slot], VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                   item.texture_samplers[slot]);
    if (in.lighting.atmosphere) {
      const auto lut = [&](uint32_t binding, rg::ImageHandle h) {
        writer.image(binding, pc.image(h).view(), pc.layout(h), in.lighting.lut_sampler);
      };
      writer.buffer(TRANSPARENT_BINDING_ATMOSPHERE, pc.buffer(in.lighting.luts.uniforms).handle());
      lut(TRANSPARENT_BINDING_TRANSMITTANCE, in.lighting.luts.transmittance);
      if (fast) {
        lut(TRANSPARENT_BINDING_AERIAL_INSCATTER, in.lighting.fast_sky.aerial_inscatter);
        lut(TRANSPARENT_BINDING_AERIAL_TRANSMITTANCE, in.lighting.fast_sky.aerial_transmittance);
      } else {
        lut(TRANSPARENT_BINDING_SCATTERING, in.lighting.luts.scattering);
        lut(TRANSPARENT_BINDING_SINGLE_MIE, in.lighting.luts.single_mie);
      }
      lut(TRANSPARENT_BINDING_IRRADIANCE, in.lighting.luts.irradiance);
    }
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
