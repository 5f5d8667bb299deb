#include "passes/atmosphere/atmosphere_node.hpp"

#include "shaders/shared/bindings.hpp"

namespace skyglass::passes::atmosphere {

core::PipelineLayout make_layout(core::Context& ctx, const std::string& name, const std::vector<NodeBinding>& rest,
                                 uint32_t push_bytes) {
  std::vector<core::DescriptorBinding> bindings{
      {ATMOSPHERE_NODE_BINDING_UNIFORMS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}};
  for (const NodeBinding& b : rest) bindings.push_back({b.binding, b.type, VK_SHADER_STAGE_COMPUTE_BIT});
  return core::PipelineLayout(ctx, name, std::move(bindings), push_bytes, VK_SHADER_STAGE_COMPUTE_BIT);
}

}  // namespace skyglass::passes::atmosphere
