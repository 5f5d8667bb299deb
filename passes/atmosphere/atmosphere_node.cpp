#include "passes/atmosphere/atmosphere_node.hpp"

namespace skyglass::passes::atmosphere {

core::PipelineLayout make_layout(core::Context& ctx, const std::string& name, const std::vector<VkDescriptorType>& rest,
                                 uint32_t push_bytes) {
  std::vector<core::DescriptorBinding> bindings{{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}};
  for (size_t i = 0; i < rest.size(); ++i)
    bindings.push_back({uint32_t(i + 1), rest[i], VK_SHADER_STAGE_COMPUTE_BIT});
  return core::PipelineLayout(ctx, name, std::move(bindings), push_bytes, VK_SHADER_STAGE_COMPUTE_BIT);
}

}  // namespace skyglass::passes::atmosphere
