#include "engine/core/pipeline.hpp"

#include "engine/core/context.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/object_counts.hpp"
#include "shaders/shader_registry.hpp"

#include <array>
#include <utility>

namespace skyglass::core {
namespace {

// A module lives only while its pipeline is created; the pipeline keeps what it needs.
struct ShaderModule {
  VkDevice device;
  VkShaderModule module = VK_NULL_HANDLE;
  ShaderModule(VkDevice d, const std::string& name) : device(d) {
    std::span<const uint32_t> code = shaders::spirv(name);
    VkShaderModuleCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
    info.codeSize = code.size_bytes();
    info.pCode = code.data();
    vk_check(vkCreateShaderModule(device, &info, nullptr, &module), "vkCreateShaderModule for '" + name + "'");
  }
  ~ShaderModule() { vkDestroyShaderModule(device, module, nullptr); }
  ShaderModule(const ShaderModule&) = delete;
  ShaderModule& operator=(const ShaderModule&) = delete;
};

VkPipelineShaderStageCreateInfo stage(VkShaderStageFlagBits bit, VkShaderModule module) {
  VkPipelineShaderStageCreateInfo s{};
  s.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  s.stage = bit;
  s.module = module;
  s.pName = "main";
  return s;
}

}  // namespace

VkPipelineColorBlendAttachmentState blend_disabled() {
  VkPipelineColorBlendAttachmentState s{};
  s.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                     VK_COLOR_COMPONENT_A_BIT;
  return s;
}

VkPipelineColorBlendAttachmentState blend_premultiplied_over() {
  VkPipelineColorBlendAttachmentState s = blend_disabled();
  s.blendEnable = VK_TRUE;
  s.srcColorBlendFactor = VK_BLEND_FACTOR_ONE;
  s.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
  s.colorBlendOp = VK_BLEND_OP_ADD;
  s.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
  s.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
  s.alphaBlendOp = VK_BLEND_OP_ADD;
  return s;
}

Pipeline::Pipeline(Context& ctx, const PipelineLayout& layout, const GraphicsPipelineDesc& desc)
    : device_(ctx.device()), bind_point_(VK_PIPELINE_BIND_POINT_GRAPHICS), layout_(&layout) {
  if (!ctx.has_device()) {  // NoDevice: a description; the shaders must still exist
    (void)shaders::spirv(desc.vertex_shader);
    (void)shaders::spirv(desc.fragment_shader);
    return;
  }
  ShaderModule vs(device_, desc.vertex_shader);
  ShaderModule fs(device_, desc.fragment_shader);
  std::array stages{stage(VK_SHADER_STAGE_VERTEX_BIT, vs.module), stage(VK_SHADER_STAGE_FRAGMENT_BIT, fs.module)};
  std::vector<VkSpecializationMapEntry> constant_entries;
  for (uint32_t i = 0; i < desc.fragment_constants.size(); ++i)
    constant_entries.push_back({i, i * uint32_t(sizeof(uint32_t)), sizeof(uint32_t)});
  VkSpecializationInfo specialization{};
  specialization.mapEntryCount = static_cast<uint32_t>(constant_entries.size());
  specialization.pMapEntries = constant_entries.data();
  specialization.dataSize = desc.fragment_constants.size() * sizeof(uint32_t);
  specialization.pData = desc.fragment_constants.data();
  if (!constant_entries.empty()) stages[1].pSpecializationInfo = &specialization;

  VkPipelineVertexInputStateCreateInfo vertex_input{};

  vertex_input.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO;
  vertex_input.vertexBindingDescriptionCount = static_cast<uint32_t>(desc.vertex_bindings.size());
  vertex_input.pVertexBindingDescriptions = desc.vertex_bindings.data();
  vertex_input.vertexAttributeDescriptionCount = static_cast<uint32_t>(desc.vertex_attributes.size());
  vertex_input.pVertexAttributeDescriptions = desc.vertex_attributes.data();

  VkPipelineInputAssemblyStateCreateInfo assembly{};

  assembly.sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO;
  assembly.topology = desc.topology;

  VkPipelineViewportStateCreateInfo viewport{};

  viewport.sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO;
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;

  VkPipelineRasterizationStateCreateInfo raster{};

  raster.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO;
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.lineWidth = 1.0f;

  VkPipelineMultisampleStateCreateInfo multisample{};

  multisample.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO;
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;

  VkPipelineDepthStencilStateCreateInfo depth{};

  depth.sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO;
  depth.depthTestEnable = desc.depth_test ? VK_TRUE : VK_FALSE;
  depth.depthWriteEnable = desc.depth_write ? VK_TRUE : VK_FALSE;
  depth.depthCompareOp = desc.depth_compare;

  std::vector<VkPipelineColorBlendAttachmentState> blend = desc.blend;
  if (blend.empty()) blend.assign(desc.color_formats.size(), blend_disabled());
  VkPipelineColorBlendStateCreateInfo blend_state{};
  blend_state.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO;
  blend_state.attachmentCount = static_cast<uint32_t>(blend.size());
  blend_state.pAttachments = blend.data();

  // Viewport/scissor follow the graph's image sizes; cull mode and front face
  // change per draw for mirrored (negative-scale) nodes. All core in Vulkan 1.3.
  std::array dynamic_states{VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR, VK_DYNAMIC_STATE_CULL_MODE,
                            VK_DYNAMIC_STATE_FRONT_FACE};
  VkPipelineDynamicStateCreateInfo dynamic{};
  dynamic.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO;
  dynamic.dynamicStateCount = static_cast<uint32_t>(dynamic_states.size());
  dynamic.pDynamicStates = dynamic_states.data();

  // Dynamic rendering: attachment formats are declared here instead of in a VkRenderPass.
  VkPipelineRenderingCreateInfo rendering{};
  rendering.sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO;
  rendering.colorAttachmentCount = static_cast<uint32_t>(desc.color_formats.size());
  rendering.pColorAttachmentFormats = desc.color_formats.data();
  rendering.depthAttachmentFormat = desc.depth_format;

  VkGraphicsPipelineCreateInfo info{};

  info.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO;
  info.pNext = &rendering;
  info.stageCount = static_cast<uint32_t>(stages.size());
  info.pStages = stages.data();
  info.pVertexInputState = &vertex_input;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blend_state;
  info.pDynamicState = &dynamic;
  info.layout = layout.handle();
  vk_check(vkCreateGraphicsPipelines(device_, ctx.pipeline_cache(), 1, &info, nullptr, &pipeline_),
           "vkCreateGraphicsPipelines for '" + desc.name + "'");
  count_created(ObjectKind::Pipeline);
  ctx.set_debug_name(VK_OBJECT_TYPE_PIPELINE, reinterpret_cast<uint64_t>(pipeline_), desc.name);
}

Pipeline::Pipeline(Context& ctx, const PipelineLayout& layout, const ComputePipelineDesc& desc)
    : device_(ctx.device()), bind_point_(VK_PIPELINE_BIND_POINT_COMPUTE), layout_(&layout) {
  if (!ctx.has_device()) {  // NoDevice: a description; the shader must still exist
    (void)shaders::spirv(desc.shader);
    return;
  }
  ShaderModule cs(device_, desc.shader);
  VkComputePipelineCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO;
  info.stage = stage(VK_SHADER_STAGE_COMPUTE_BIT, cs.module);
  info.layout = layout.handle();
  vk_check(vkCreateComputePipelines(device_, ctx.pipeline_cache(), 1, &info, nullptr, &pipeline_),
           "vkCreateComputePipelines for '" + desc.name + "'");
  count_created(ObjectKind::Pipeline);
  ctx.set_debug_name(VK_OBJECT_TYPE_PIPELINE, reinterpret_cast<uint64_t>(pipeline_), desc.name);
}

Pipeline::Pipeline(Pipeline&& other) noexcept { *this = std::move(other); }

Pipeline& Pipeline::operator=(Pipeline&& other) noexcept {
  if (this != &other) {
    reset();
    device_ = std::exchange(other.device_, VK_NULL_HANDLE);
    pipeline_ = std::exchange(other.pipeline_, VK_NULL_HANDLE);
    bind_point_ = other.bind_point_;
    layout_ = other.layout_;
  }
  return *this;
}

Pipeline::~Pipeline() { reset(); }

void Pipeline::reset() {
  if (device_ != VK_NULL_HANDLE && pipeline_ != VK_NULL_HANDLE) {
    vkDestroyPipeline(device_, pipeline_, nullptr);
    count_destroyed(ObjectKind::Pipeline);
  }
  pipeline_ = VK_NULL_HANDLE;
  device_ = VK_NULL_HANDLE;
}

}  // namespace skyglass::core
