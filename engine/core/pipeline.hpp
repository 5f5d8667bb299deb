#pragma once
// Pipelines built from the SPIR-V embedded at build time (shaders/shader_registry.hpp).
// Graphics pipelines use dynamic rendering (no VkRenderPass) and keep viewport,
// scissor, cull mode and front face dynamic: one pipeline serves every output
// size and both windings (negative-scale glTF nodes flip the front face per draw).
#include "engine/core/descriptors.hpp"

#include <vulkan/vulkan_core.h>

#include <string>
#include <vector>

namespace skyglass::core {

class Context;

struct GraphicsPipelineDesc {
  std::string name;             ///< for errors and debug names
  std::string vertex_shader;    ///< embedded shader file name, e.g. "gbuffer.vert"
  std::string fragment_shader;  ///< e.g. "gbuffer.frag"
  std::vector<VkVertexInputBindingDescription> vertex_bindings;
  std::vector<VkVertexInputAttributeDescription> vertex_attributes;
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  bool depth_test = false;
  bool depth_write = false;
  VkCompareOp depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
  std::vector<VkFormat> color_formats;
  VkFormat depth_format = VK_FORMAT_UNDEFINED;
  /// One entry per color attachment; empty means "no blending" for all.
  std::vector<VkPipelineColorBlendAttachmentState> blend;
  /// Fragment-stage specialization constants: entry i is `constant_id = i`
  /// (a 32-bit uint, or a bool as VkBool32). Empty: the shader's defaults.
  std::vector<uint32_t> fragment_constants;
};

struct ComputePipelineDesc {
  std::string name;
  std::string shader;  ///< e.g. "transmittance.comp"
};

/// A pipeline and the layout it was made with (the layout is shared, not owned).
class Pipeline {
 public:
  Pipeline() = default;
  Pipeline(Context& ctx, const PipelineLayout& layout, const GraphicsPipelineDesc& desc);
  Pipeline(Context& ctx, const PipelineLayout& layout, const ComputePipelineDesc& desc);
  Pipeline(Pipeline&& other) noexcept;
  Pipeline& operator=(Pipeline&& other) noexcept;
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;
  ~Pipeline();

  VkPipeline handle() const { return pipeline_; }
  VkPipelineBindPoint bind_point() const { return bind_point_; }
  const PipelineLayout& layout() const { return *layout_; }
  void bind(VkCommandBuffer cmd) const { vkCmdBindPipeline(cmd, bind_point_, pipeline_); }

 private:
  void reset();
  VkDevice device_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  VkPipelineBindPoint bind_point_ = VK_PIPELINE_BIND_POINT_GRAPHICS;
  const PipelineLayout* layout_ = nullptr;
};

/// Blend state for premultiplied "over" (src + (1 - src.a) * dst).
VkPipelineColorBlendAttachmentState blend_premultiplied_over();
/// Blend state that writes the source unchanged.
VkPipelineColorBlendAttachmentState blend_disabled();

}  // namespace skyglass::core
