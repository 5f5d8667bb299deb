#pragma once
// Descriptor layouts and push descriptors. Every pass binds its resources with
// VK_KHR_push_descriptor (lavapipe and desktop drivers have it): the render
// graph may recreate transient images between frames, and pushing descriptors at
// record time means no descriptor set can ever point at a stale image view.
#include <vulkan/vulkan_core.h>

#include <cstdint>
#include <string>
#include <vector>

namespace skyglass::core {

class Context;

struct DescriptorBinding {
  uint32_t binding = 0;
  VkDescriptorType type = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  VkShaderStageFlags stages = VK_SHADER_STAGE_FRAGMENT_BIT;
};

/// Push-descriptor set 0 plus a push-constant range.
class PipelineLayout {
 public:
  PipelineLayout() = default;
  PipelineLayout(Context& ctx, std::string name, std::vector<DescriptorBinding> bindings,
                 uint32_t push_constant_bytes = 0,
                 VkShaderStageFlags push_constant_stages = VK_SHADER_STAGE_ALL_GRAPHICS);
  PipelineLayout(PipelineLayout&& other) noexcept;
  PipelineLayout& operator=(PipelineLayout&& other) noexcept;
  PipelineLayout(const PipelineLayout&) = delete;
  PipelineLayout& operator=(const PipelineLayout&) = delete;
  ~PipelineLayout();

  VkPipelineLayout handle() const { return layout_; }
  VkDescriptorSetLayout set_layout() const { return set_layout_; }
  const std::vector<DescriptorBinding>& bindings() const { return bindings_; }
  VkShaderStageFlags push_constant_stages() const { return push_stages_; }
  uint32_t push_constant_bytes() const { return push_bytes_; }
  const std::string& name() const { return name_; }

 private:
  void reset();
  VkDevice device_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  std::vector<DescriptorBinding> bindings_;
  uint32_t push_bytes_ = 0;
  VkShaderStageFlags push_stages_ = 0;
  std::string name_;
};

/// Collects the writes of one push-descriptor set and pushes them. push()
/// refuses a set in which any binding of the layout was left unwritten: an
/// unwritten sampler binding crashes lavapipe (shared/notes/lavapipe.md, trap 2).
class DescriptorWriter {
 public:
  explicit DescriptorWriter(const PipelineLayout& layout) : layout_(layout) {}
  DescriptorWriter& image(uint32_t binding, VkImageView view, VkImageLayout layout,
                          VkSampler sampler = VK_NULL_HANDLE);
  DescriptorWriter& buffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset = 0,
                           VkDeviceSize range = VK_WHOLE_SIZE);
  void push(Context& ctx, VkCommandBuffer cmd, VkPipelineBindPoint bind_point) const;

 private:
  struct Entry {
    uint32_t binding;
    VkDescriptorImageInfo image{};
    VkDescriptorBufferInfo buffer{};
    bool is_image = false;
  };
  const PipelineLayout& layout_;
  std::vector<Entry> entries_;
};

}  // namespace skyglass::core
