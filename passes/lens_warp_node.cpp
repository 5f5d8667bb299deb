#include "passes/lens_warp_node.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/context.hpp"
#include "engine/core/descriptors.hpp"
#include "engine/core/image.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/bindings.hpp"

#include <glm/glm.hpp>

namespace skyglass::passes {

LensWarpNode::LensWarpNode(core::Context& ctx)
    : layout_(ctx, "lens_warp",
              {{LENS_WARP_BINDING_SOURCE_RADIANCE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
               {LENS_WARP_BINDING_SOURCE_DISTANCE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
               {LENS_WARP_BINDING_MAP, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
               {LENS_WARP_BINDING_RADIANCE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
               {LENS_WARP_BINDING_DISTANCE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}},
              sizeof(glm::uvec4), VK_SHADER_STAGE_COMPUTE_BIT) {
  pipeline_ = core::Pipeline(ctx, layout_,
                             core::ComputePipelineDesc{"lens_warp", shaders::name(shaders::ShaderId::lens_warp_comp)});
}

FrameImages LensWarpNode::add(rg::RenderGraph& graph, const FrameImages& source, rg::BufferHandle map,
                              uint32_t source_width, uint32_t source_height, uint32_t width, uint32_t height) const {
  struct Data {
    rg::ImageHandle source_radiance, source_distance, radiance, distance;
    rg::BufferHandle map;
    glm::uvec4 sizes{0};
  };
  const Data& data = graph.add_pass<Data>(
      "lens_warp", rg::PassType::Compute,
      [&](rg::PassBuilder& b, Data& d) {
        d.sizes = glm::uvec4(width, height, source_width, source_height);
        d.source_radiance = b.read(source.radiance, rg::Access::StorageImageRead, rg::Stage::Compute);
        d.source_distance = b.read(source.distance, rg::Access::StorageImageRead, rg::Stage::Compute);
        d.map = b.read(map, rg::Access::StorageBufferRead, rg::Stage::Compute);
        d.radiance = b.write(b.create_image("lens_warp.radiance", {width, height, 1, 1, 1, k_radiance_format}),
                             rg::Access::StorageImageWrite, rg::Stage::Compute);
        d.distance = b.write(b.create_image("lens_warp.distance", {width, height, 1, 1, 1, k_distance_format}),
                             rg::Access::StorageImageWrite, rg::Stage::Compute);
      },
      [this](const Data& d, rg::PassContext& pc) {
        VkCommandBuffer cmd = pc.cmd();
        pipeline_.bind(cmd);
        core::DescriptorWriter(layout_)
            .image(LENS_WARP_BINDING_SOURCE_RADIANCE, pc.image(d.source_radiance).view(), pc.layout(d.source_radiance))
            .image(LENS_WARP_BINDING_SOURCE_DISTANCE, pc.image(d.source_distance).view(), pc.layout(d.source_distance))
            .buffer(LENS_WARP_BINDING_MAP, pc.buffer(d.map).handle())
            .image(LENS_WARP_BINDING_RADIANCE, pc.image(d.radiance).view(), pc.layout(d.radiance))
            .image(LENS_WARP_BINDING_DISTANCE, pc.image(d.distance).view(), pc.layout(d.distance))
            .push(pc.context(), cmd, VK_PIPELINE_BIND_POINT_COMPUTE);
        vkCmdPushConstants(cmd, layout_.handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(d.sizes), &d.sizes);
        vkCmdDispatch(cmd, (d.sizes.x + 7) / 8, (d.sizes.y + 7) / 8, 1);
      });
  return FrameImages{data.radiance, data.distance};
}

}  // namespace skyglass::passes
