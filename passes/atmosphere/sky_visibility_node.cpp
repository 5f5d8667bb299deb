#include "passes/atmosphere/sky_visibility_node.hpp"

#include "rendergraph/executor/imports.hpp"

#include "engine/core/context.hpp"
#include "engine/core/image.hpp"
#include "passes/atmosphere/atmosphere_node.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/bindings.hpp"

#include <cstring>

namespace skyglass::passes::atmosphere {
namespace {

// The host clears the predicate before the frame and reads it after.
constexpr rg::ResourceState k_host_written{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_WRITE_BIT,
                                           VK_IMAGE_LAYOUT_UNDEFINED};
constexpr rg::ResourceState k_host_read{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT,
                                        VK_IMAGE_LAYOUT_UNDEFINED};
// atmosphere_sky_visibility.comp: 8 x 8 invocations, each over an 8 x 8 texel tile.
constexpr uint32_t k_texels_per_group = 8 * 8;

}  // namespace

SkyVisibilityNode::SkyVisibilityNode(core::Context& ctx)
    : layout_(ctx, k_pass_name,
              {{SKY_VISIBILITY_BINDING_DEPTH, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_COMPUTE_BIT},
               {SKY_VISIBILITY_BINDING_PREDICATE, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}},
              0, VK_SHADER_STAGE_COMPUTE_BIT),
      pipeline_(
          ctx, layout_,
          core::ComputePipelineDesc{k_pass_name, shaders::name(shaders::ShaderId::atmosphere_sky_visibility_comp)}),
      nearest_(ctx, VK_FILTER_NEAREST, VK_FILTER_NEAREST, VK_SAMPLER_MIPMAP_MODE_NEAREST,
               VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
               VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, 0.0f),
      // Host-visible: cleared and read by the host, with no copy pass around it.
      predicate_(
          ctx, sizeof(uint32_t),
          VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
              (ctx.features().conditional_rendering ? VkBufferUsageFlags(VK_BUFFER_USAGE_CONDITIONAL_RENDERING_BIT_EXT)
                                                    : 0u),
          core::MemoryUsage::Readback, k_predicate_name) {}

void SkyVisibilityNode::begin_frame() {
  const uint32_t zero = 0;
  std::memcpy(predicate_.mapped(), &zero, sizeof zero);
}

bool SkyVisibilityNode::sky_visible() const {
  uint32_t value = 0;
  std::memcpy(&value, predicate_.mapped(), sizeof value);
  return value != 0;
}

rg::BufferHandle SkyVisibilityNode::add(rg::RenderGraph& graph, rg::ImageHandle depth, uint32_t width,
                                        uint32_t height) const {
  struct Data {
    rg::ImageHandle depth;
    rg::BufferHandle predicate;
    uint32_t width = 0, height = 0;
  };
  const rg::BufferHandle predicate =
      rg::import_buffer(graph, predicate_, k_host_written, k_host_read);
  const Data& data = graph.add_pass<Data>(
      k_pass_name, rg::PassType::Compute,
      [&](rg::PassBuilder& b, Data& d) {
        d.depth = b.read(depth, rg::Access::Sampled, rg::Stage::Compute);
        d.predicate = b.write(predicate, rg::Access::StorageBufferWrite, rg::Stage::Compute);
        d.width = width;
        d.height = height;
      },
      [this](const Data& d, rg::PassContext& pc) {
        pipeline_.bind(pc.cmd());
        core::DescriptorWriter(layout_)
            .image(SKY_VISIBILITY_BINDING_DEPTH, pc.image(d.depth).view(), pc.layout(d.depth), nearest_.handle())
            .buffer(SKY_VISIBILITY_BINDING_PREDICATE, pc.buffer(d.predicate).handle())
            .push(pc.context(), pc.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE);
        vkCmdDispatch(pc.cmd(), groups(d.width, k_texels_per_group), groups(d.height, k_texels_per_group), 1);
      });
  return data.predicate;
}

}  // namespace skyglass::passes::atmosphere
