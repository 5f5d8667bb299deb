#include "passes/atmosphere/sky_view_node.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "passes/atmosphere/fast_sky_table_inputs.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/bindings.hpp"

#include <stdexcept>

namespace skyglass::passes::atmosphere {

SkyViewNode::SkyViewNode(core::Context& ctx)
    : layout_(fast_sky_table_layout(ctx, "fast_sky.sky_view", true,
                                    {{SKY_VIEW_BINDING_OUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}})),
      pipeline_(
          ctx, layout_,
          core::ComputePipelineDesc{"fast_sky.sky_view", shaders::name(shaders::ShaderId::atmosphere_sky_view_comp)}) {}

rg::ImageHandle SkyViewNode::add(rg::RenderGraph& graph, const LutHandles& luts, rg::BufferHandle lighting,
                                 VkSampler linear, uint32_t width, uint32_t height, uint64_t cache_key,
                                 rg::BufferHandle condition) const {
  if (width < 2 || height < 4 || height % 2 != 0)
    throw std::invalid_argument("sky-view LUT size " + std::to_string(width) + "x" + std::to_string(height) +
                                ": needs width >= 2 and an even height >= 4 (one half per ray family)");
  struct Data {
    FastSkyTableInputs in;
    rg::ImageHandle out;
    uint32_t width = 0, height = 0;
  };
  const rg::ImageHandle table = graph.persistent_image(table_id(), table2d(width, height));
  const Data& data = graph.add_pass<Data>(
      k_pass_name, rg::PassType::Compute,
      [&](rg::PassBuilder& b, Data& d) {
        if (condition.valid()) b.conditional_on(condition);
        d.in = read_fast_sky_table_inputs(b, luts, lighting, linear, true);
        d.out = b.write(table, rg::Access::StorageImageWrite, rg::Stage::Compute);
        d.width = width;
        d.height = height;
        b.set_cache_key(cache_id(), cache_key);
      },
      [this](const Data& d, rg::PassContext& pc) {
        pipeline_.bind(pc.cmd());
        core::DescriptorWriter writer(layout_);
        write_fast_sky_table_inputs(writer, pc, d.in);
        writer.image(SKY_VIEW_BINDING_OUT, pc.image(d.out).view(), pc.layout(d.out))
            .push(pc.context(), pc.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE);
        vkCmdDispatch(pc.cmd(), groups(d.width, 8), groups(d.height, 8), 1);
      });
  return data.out;
}

}  // namespace skyglass::passes::atmosphere
