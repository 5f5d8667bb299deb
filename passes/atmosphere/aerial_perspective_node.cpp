#include "passes/atmosphere/aerial_perspective_node.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "passes/atmosphere/fast_sky_table_inputs.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/bindings.hpp"

#include <stdexcept>
#include <string>

namespace skyglass::passes::atmosphere {

AerialPerspectiveNode::AerialPerspectiveNode(core::Context& ctx)
    : layout_(fast_sky_table_layout(ctx, "fast_sky.aerial_perspective", false,
                                    {{AERIAL_PERSPECTIVE_BINDING_CAMERA, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER},
                                     {AERIAL_PERSPECTIVE_BINDING_INSCATTER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                                     {AERIAL_PERSPECTIVE_BINDING_TRANSMITTANCE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}})),
      pipeline_(ctx, layout_,
                core::ComputePipelineDesc{"fast_sky.aerial_perspective",
                                          shaders::name(shaders::ShaderId::atmosphere_aerial_perspective_comp)}) {}

AerialPerspectiveNode::Volume AerialPerspectiveNode::add(rg::RenderGraph& graph, const LutHandles& luts,
                                                         rg::BufferHandle camera, rg::BufferHandle lighting,
                                                         VkSampler linear, glm::uvec3 size, uint64_t cache_key) const {
  if (size.x < 2 || size.y < 2 || size.z < 2)
    throw std::invalid_argument("aerial-perspective froxel size " + std::to_string(size.x) + "x" +
                                std::to_string(size.y) + "x" + std::to_string(size.z) + ": needs at least 2 per axis");
  struct Data {
    FastSkyTableInputs in;
    rg::BufferHandle camera;
    Volume out;
    glm::uvec3 size{0};
  };
  const rg::ImageDesc desc{size.x, size.y, size.z, 1, 1, k_fp32};
  const rg::ImageHandle inscatter = graph.persistent_image(rg::PersistentId("fast_sky.aerial_inscatter"), desc);
  const rg::ImageHandle transmittance = graph.persistent_image(rg::PersistentId("fast_sky.aerial_transmittance"), desc);
  const Data& data = graph.add_pass<Data>(
      "fast_sky.aerial_perspective", rg::PassType::Compute,
      [&](rg::PassBuilder& b, Data& d) {
        d.in = read_fast_sky_table_inputs(b, luts, lighting, linear, false);
        d.camera = b.read(camera, rg::Access::UniformBuffer, rg::Stage::Compute);
        d.out.inscatter = b.write(inscatter, rg::Access::StorageImageWrite, rg::Stage::Compute);
        d.out.transmittance = b.write(transmittance, rg::Access::StorageImageWrite, rg::Stage::Compute);
        d.size = size;
        b.set_cache_key(rg::PersistentId("fast_sky.aerial_perspective"), cache_key);
      },
      [this](const Data& d, rg::PassContext& pc) {
        pipeline_.bind(pc.cmd());
        core::DescriptorWriter writer(layout_);
        write_fast_sky_table_inputs(writer, pc, d.in);
        writer.buffer(AERIAL_PERSPECTIVE_BINDING_CAMERA, pc.buffer(d.camera).handle())
            .image(AERIAL_PERSPECTIVE_BINDING_INSCATTER, pc.image(d.out.inscatter).view(), pc.layout(d.out.inscatter))
            .image(AERIAL_PERSPECTIVE_BINDING_TRANSMITTANCE, pc.image(d.out.transmittance).view(),
                   pc.layout(d.out.transmittance))
            .push(pc.context(), pc.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE);
        vkCmdDispatch(pc.cmd(), groups(d.size.x, 4), groups(d.size.y, 4), groups(d.size.z, 4));
      });
  return data.out;
}

}  // namespace skyglass::passes::atmosphere
