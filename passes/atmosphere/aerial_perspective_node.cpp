#include "passes/atmosphere/aerial_perspective_node.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "rendergraph/executor/pass_context.hpp"

#include <stdexcept>
#include <string>

namespace skyglass::passes::atmosphere {

AerialPerspectiveNode::AerialPerspectiveNode(core::Context& ctx)
    : layout_(make_layout(ctx, "fast_sky.aerial_perspective",
                          {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                           VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                           VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
                           VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                          0)),
      pipeline_(ctx, layout_,
                core::ComputePipelineDesc{"fast_sky.aerial_perspective", "atmosphere_aerial_perspective.comp"}) {}

AerialPerspectiveNode::Volume AerialPerspectiveNode::add(rg::RenderGraph& graph, const LutHandles& luts,
                                                         rg::BufferHandle camera, rg::BufferHandle lighting,
                                                         VkSampler linear, glm::uvec3 size, uint64_t cache_key) const {
  if (size.x < 2 || size.y < 2 || size.z < 2)
    throw std::invalid_argument("aerial-perspective froxel size " + std::to_string(size.x) + "x" +
                                std::to_string(size.y) + "x" + std::to_string(size.z) + ": needs at least 2 per axis");
  struct Data {
    LutHandles luts;
    rg::BufferHandle camera, lighting;
    Volume out;
    VkSampler linear = VK_NULL_HANDLE;
    glm::uvec3 size{0};
  };
  const rg::ImageDesc desc{size.x, size.y, size.z, 1, 1, k_fp32};
  const rg::ImageHandle inscatter = graph.persistent_image("fast_sky.aerial_inscatter", desc);
  const rg::ImageHandle transmittance = graph.persistent_image("fast_sky.aerial_transmittance", desc);
  const Data& data = graph.add_pass<Data>(
      "fast_sky.aerial_perspective", rg::PassType::Compute,
      [&](rg::PassBuilder& b, Data& d) {
        d.luts.uniforms = b.read(luts.uniforms, rg::Access::UniformBuffer, rg::Stage::Compute);
        d.camera = b.read(camera, rg::Access::UniformBuffer, rg::Stage::Compute);
        d.lighting = b.read(lighting, rg::Access::UniformBuffer, rg::Stage::Compute);
        d.luts.transmittance = b.read(luts.transmittance, rg::Access::Sampled, rg::Stage::Compute);
        d.luts.scattering = b.read(luts.scattering, rg::Access::Sampled, rg::Stage::Compute);
        d.luts.single_mie = b.read(luts.single_mie, rg::Access::Sampled, rg::Stage::Compute);
        d.out.inscatter = b.write(inscatter, rg::Access::StorageImageWrite, rg::Stage::Compute);
        d.out.transmittance = b.write(transmittance, rg::Access::StorageImageWrite, rg::Stage::Compute);
        d.linear = linear;
        d.size = size;
        b.set_cache_key(cache_key);
      },
      [this](const Data& d, rg::PassContext& pc) {
        pipeline_.bind(pc.cmd());
        const auto lut = [&](rg::ImageHandle h) { return pc.image(h).view(); };
        core::DescriptorWriter(layout_)
            .buffer(0, pc.buffer(d.luts.uniforms).handle())
            .buffer(1, pc.buffer(d.camera).handle())
            .buffer(2, pc.buffer(d.lighting).handle())
            .image(3, lut(d.luts.transmittance), pc.layout(d.luts.transmittance), d.linear)
            .image(4, lut(d.luts.scattering), pc.layout(d.luts.scattering), d.linear)
            .image(5, lut(d.luts.single_mie), pc.layout(d.luts.single_mie), d.linear)
            .image(6, pc.image(d.out.inscatter).view(), pc.layout(d.out.inscatter))
            .image(7, pc.image(d.out.transmittance).view(), pc.layout(d.out.transmittance))
            .push(pc.context(), pc.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE);
        vkCmdDispatch(pc.cmd(), groups(d.size.x, 4), groups(d.size.y, 4), groups(d.size.z, 4));
      });
  return data.out;
}

}  // namespace skyglass::passes::atmosphere
