#include "passes/atmosphere/atmosphere_node.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "engine/core/pipeline.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shared/bindings.hpp"

namespace skyglass::passes::atmosphere {

core::PipelineLayout make_layout(core::Context& ctx, const std::string& name, const std::vector<NodeBinding>& rest,
                                 uint32_t push_bytes) {
  std::vector<core::DescriptorBinding> bindings{
      {ATMOSPHERE_NODE_BINDING_UNIFORMS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}};
  for (const NodeBinding& b : rest) bindings.push_back({b.binding, b.type, VK_SHADER_STAGE_COMPUTE_BIT});
  return core::PipelineLayout(ctx, name, std::move(bindings), push_bytes, VK_SHADER_STAGE_COMPUTE_BIT);
}

rg::BufferHandle declare_node_pass(rg::PassBuilder& b, const NodeInputs& in, const rg::PersistentId& id,
                                   uint64_t cache_key) {
  b.set_cache_key(id, cache_key);
  return b.read(in.uniforms, rg::Access::UniformBuffer, rg::Stage::Compute);
}

NodeDispatch::NodeDispatch(rg::PassContext& pc, const core::Pipeline& pipeline, rg::BufferHandle uniforms)
    : pc_(pc), pipeline_(pipeline), writer_(pipeline.layout()) {
  writer_.buffer(ATMOSPHERE_NODE_BINDING_UNIFORMS, pc.buffer(uniforms).handle());
}

NodeDispatch& NodeDispatch::sampled(uint32_t binding, rg::ImageHandle table, VkSampler sampler) {
  writer_.image(binding, pc_.image(table).view(), pc_.layout(table), sampler);
  return *this;
}

NodeDispatch& NodeDispatch::storage(uint32_t binding, rg::ImageHandle table) {
  writer_.image(binding, pc_.image(table).view(), pc_.layout(table));
  return *this;
}

NodeDispatch& NodeDispatch::buffer(uint32_t binding, rg::BufferHandle buffer) {
  writer_.buffer(binding, pc_.buffer(buffer).handle());
  return *this;
}

void NodeDispatch::record(const void* constants, uint32_t bytes, uint32_t x, uint32_t y, uint32_t z) {
  VkCommandBuffer cmd = pc_.cmd();
  pipeline_.bind(cmd);
  writer_.push(pc_.context(), cmd, VK_PIPELINE_BIND_POINT_COMPUTE);
  vkCmdPushConstants(cmd, pipeline_.layout().handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, bytes, constants);
  vkCmdDispatch(cmd, x, y, z);
}

}  // namespace skyglass::passes::atmosphere
