#include "engine/core/descriptors.hpp"

#include "engine/core/context.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/object_counts.hpp"

#include <algorithm>
#include <mutex>
#include <stdexcept>
#include <utility>

namespace skyglass::core {

PipelineLayout::PipelineLayout(Context& ctx, std::string name, std::vector<DescriptorBinding> bindings,
                               uint32_t push_constant_bytes, VkShaderStageFlags push_constant_stages)
    : device_(ctx.device()),
      bindings_(std::move(bindings)),
      push_bytes_(push_constant_bytes),
      push_stages_(push_constant_stages),
      name_(std::move(name)) {
  if (push_constant_bytes > ctx.limits().maxPushConstantsSize)
    throw std::invalid_argument("pipeline layout '" + name_ + "' needs " + std::to_string(push_constant_bytes) +
                                " bytes of push constants; the device allows " +
                                std::to_string(ctx.limits().maxPushConstantsSize));
  if (!ctx.has_device()) return;  // NoDevice: a description
  std::vector<VkDescriptorSetLayoutBinding> vk_bindings;
  for (const DescriptorBinding& b : bindings_) {
    VkDescriptorSetLayoutBinding vb{};
    vb.binding = b.binding;
    vb.descriptorType = b.type;
    vb.descriptorCount = 1;
    vb.stageFlags = b.stages;
    vk_bindings.push_back(vb);
  }
  VkDescriptorSetLayoutCreateInfo set_info{};
  set_info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
  // Push descriptors: written into the command buffer, no pool or set lifetime to manage.
  set_info.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
  set_info.bindingCount = static_cast<uint32_t>(vk_bindings.size());
  set_info.pBindings = vk_bindings.data();
  vk_check(vkCreateDescriptorSetLayout(device_, &set_info, nullptr, &set_layout_),
           "vkCreateDescriptorSetLayout for '" + name_ + "'");

  VkPushConstantRange range{push_constant_stages, 0, push_constant_bytes};
  VkPipelineLayoutCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
  info.setLayoutCount = 1;
  info.pSetLayouts = &set_layout_;
  info.pushConstantRangeCount = push_constant_bytes > 0 ? 1 : 0;
  info.pPushConstantRanges = &range;
  vk_check(vkCreatePipelineLayout(device_, &info, nullptr, &layout_), "vkCreatePipelineLayout for '" + name_ + "'");
  count_created(ObjectKind::PipelineLayout);
  ctx.set_debug_name(VK_OBJECT_TYPE_PIPELINE_LAYOUT, reinterpret_cast<uint64_t>(layout_), name_);
}

PipelineLayout::PipelineLayout(PipelineLayout&& other) noexcept { *this = std::move(other); }

PipelineLayout& PipelineLayout::operator=(PipelineLayout&& other) noexcept {
  if (this != &other) {
    reset();
    device_ = std::exchange(other.device_, VK_NULL_HANDLE);
    layout_ = std::exchange(other.layout_, VK_NULL_HANDLE);
    set_layout_ = std::exchange(other.set_layout_, VK_NULL_HANDLE);
    bindings_ = std::move(other.bindings_);
    push_bytes_ = other.push_bytes_;
    push_stages_ = other.push_stages_;
    name_ = std::move(other.name_);
  }
  return *this;
}

PipelineLayout::~PipelineLayout() { reset(); }

void PipelineLayout::reset() {
  if (device_ == VK_NULL_HANDLE) return;
  vkDestroyPipelineLayout(device_, layout_, nullptr);
  vkDestroyDescriptorSetLayout(device_, set_layout_, nullptr);
  if (layout_ != VK_NULL_HANDLE) count_destroyed(ObjectKind::PipelineLayout);
  device_ = VK_NULL_HANDLE;
}

DescriptorWriter& DescriptorWriter::image(uint32_t binding, VkImageView view, VkImageLayout layout,
                                          VkSampler sampler) {
  Entry e{};
  e.binding = binding;
  e.is_image = true;
  e.image = VkDescriptorImageInfo{sampler, view, layout};
  entries_.push_back(e);
  return *this;
}

DescriptorWriter& DescriptorWriter::buffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset,
                                           VkDeviceSize range) {
  Entry e{};
  e.binding = binding;
  e.buffer = VkDescriptorBufferInfo{buffer, offset, range};
  entries_.push_back(e);
  return *this;
}

namespace {
PFN_vkCmdPushDescriptorSetKHR push_descriptor_fn(VkDevice device) {
  // Extension entry points come from the device; cache per device.
  static std::mutex mutex;
  static VkDevice cached_device = VK_NULL_HANDLE;
  static PFN_vkCmdPushDescriptorSetKHR cached = nullptr;
  std::lock_guard lock(mutex);
  if (device != cached_device) {
    cached = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(vkGetDeviceProcAddr(device, "vkCmdPushDescriptorSetKHR"));
    cached_device = device;
  }
  if (cached == nullptr)
    throw std::runtime_error("vkCmdPushDescriptorSetKHR is unavailable: the device lacks VK_KHR_push_descriptor");
  return cached;
}
}  // namespace

void DescriptorWriter::push(Context& ctx, VkCommandBuffer cmd, VkPipelineBindPoint bind_point) const {
  std::vector<VkWriteDescriptorSet> writes;
  writes.reserve(entries_.size());
  for (const DescriptorBinding& b : layout_.bindings()) {
    auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.binding == b.binding; });
    if (it == entries_.end())
      throw std::logic_error("descriptor binding " + std::to_string(b.binding) + " of '" + layout_.name() +
                             "' was not written before push()");
    VkWriteDescriptorSet w{};
    w.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    w.dstBinding = b.binding;
    w.descriptorCount = 1;
    w.descriptorType = b.type;
    if (it->is_image)
      w.pImageInfo = &it->image;
    else
      w.pBufferInfo = &it->buffer;
    writes.push_back(w);
  }
  push_descriptor_fn(ctx.device())(cmd, bind_point, layout_.handle(), 0, static_cast<uint32_t>(writes.size()),
                                   writes.data());
}

}  // namespace skyglass::core
