#include "passes/atmosphere/sky_view_node.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "rendergraph/executor/pass_context.hpp"

#include <stdexcept>

namespace skyglass::passes::atmosphere {

SkyViewNode::SkyViewNode(core::Context& ctx)
    : layout_(make_layout(ctx, "fast_sky.sky_view",
                          {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                           VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                           VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                          0)),
      pipeline_(ctx, layout_, core::ComputePipelineDesc{"fast_sky.sky_view", "atmosphere_sky_view.comp"}) {}

rg::ImageHandle SkyViewNode::add(rg::RenderGraph& graph, const LutHandles& luts, rg::BufferHandle lighting,
                                 VkSampler linear, uint32_t width, uint32_t height, uint64_t cache_key) const {
  if (width < 2 || height < 4 || height % 2 != 0)
    throw std::invalid_argument("sky-view LUT size " + std::to_string(width) + "x" + std::to_string(height) +
                                ": needs width >= 2 and an even height >= 4 (one half per ray family)");
  struct Data {
    LutHandles luts;
    rg::BufferHandle lighting;
    rg::ImageHandle out;
    VkSampler linear = VK_NULL_HANDLE;
    uint32_t width = 0, height = 0;
  };
  const rg::ImageHandle table = graph.persistent_image("fast_sky.sky_view", table2d(width, height));
  const Data& data = graph.add_pass<Data>(
      "fast_sky.sky_view", rg::PassType::Compute,
      [&](rg::PassBuilder& b, Data& d) {
        d.luts.uniforms = b.read(luts.uniforms, rg::Access::UniformBuffer, rg::Stage::Compute);
        d.lighting = b.read(lighting, rg::Access::UniformBuffer, rg::Stage::Compute);
        d.luts.transmittance = b.read(luts.transmittance, rg::Access::Sampled, rg::Stage::Compute);
        d.luts.scattering = b.read(luts.scattering, rg::Access::Sampled, rg::Stage::Compute);
        d.luts.single_mie = b.read(luts.single_mie, rg::Access::Sampled, rg::Stage::Compute);
        d.luts.irradiance = b.read(luts.irradiance, rg::Access::Sampled, rg::Stage::Compute);
        d.out = b.write(table, rg::Access::StorageImageWrite, rg::Stage::Compute);
        d.linear = linear;
        d.width = width;
        d.height = height;
        b.set_cache_key(cache_key);
      },
      [this](const Data& d, rg::PassContext& pc) {
        pipeline_.bind(pc.cmd());
        const auto lut = [&](rg::ImageHandle h) { return pc.image(h).view(); };
        core::DescriptorWriter(layout_)
            .buffer(0, pc.buffer(d.luts.uniforms).handle())
            .buffer(1, pc.buffer(d.lighting).handle())
            .image(2, lut(d.luts.transmittance), pc.layout(d.luts.transmittance), d.linear)
            .image(3, lut(d.luts.scattering), pc.layout(d.luts.scattering), d.linear)
            .image(4, lut(d.luts.single_mie), pc.layout(d.luts.single_mie), d.linear)
            .image(5, lut(d.luts.irradiance), pc.layout(d.luts.irradiance), d.linear)
            .image(6, pc.image(d.out).view(), pc.layout(d.out))
            .push(pc.context(), pc.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE);
        vkCmdDispatch(pc.cmd(), groups(d.width, 8), groups(d.height, 8), 1);
      });
  return data.out;
}

}  // namespace skyglass::passes::atmosphere
