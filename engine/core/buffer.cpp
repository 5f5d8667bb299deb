#include "engine/core/buffer.hpp"

#include <cstdio>
#include <stdexcept>
#include <utility>

#include "engine/core/context.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/object_counts.hpp"

namespace skyglass::core {

Buffer::Buffer(Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUsage memory,
               std::string name)
    : ctx_(&ctx), size_(size), usage_(usage), name_(std::move(name)) {
  if (size == 0) throw std::invalid_argument("buffer '" + name_ + "': size must be > 0");
  if (!ctx.has_device()) {
    if (memory != MemoryUsage::DeviceLocal) {
      host_ = std::make_unique<std::byte[]>(size);
      allocation_.mapped = host_.get();
    }
    return;
  }
  VkBufferCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;  // one queue family
  vk_check(vkCreateBuffer(ctx.device(), &info, nullptr, &buffer_),
           "vkCreateBuffer '" + name_ + "' (" + format_bytes(size) + ")");
  count_created(ObjectKind::Buffer);
  try {
    VkMemoryRequirements requirements;
    vkGetBufferMemoryRequirements(ctx.device(), buffer_, &requirements);
    allocation_ = ctx.memory().allocate(requirements, memory, /*linear=*/true, name_);
    vk_check(vkBindBufferMemory(ctx.device(), buffer_, allocation_.memory, allocation_.offset),
             "vkBindBufferMemory '" + name_ + "'");
  } catch (...) {
    release();
    throw;
  }
  ctx.set_debug_name(VK_OBJECT_TYPE_BUFFER, reinterpret_cast<uint64_t>(buffer_), name_);
}

Buffer::~Buffer() {
  release();
}

Buffer::Buffer(Buffer&& other) noexcept
    : ctx_(other.ctx_),
      buffer_(std::exchange(other.buffer_, VK_NULL_HANDLE)),
      size_(std::exchange(other.size_, 0)),
      usage_(other.usage_),
      allocation_(std::exchange(other.allocation_, Allocation{})),
      name_(std::move(other.name_)),
      host_(std::move(other.host_)) {}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
  if (this != &other) {
    release();
    ctx_ = other.ctx_;
    buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
    size_ = std::exchange(other.size_, 0);
    usage_ = other.usage_;
    allocation_ = std::exchange(other.allocation_, Allocation{});
    name_ = std::move(other.name_);
    host_ = std::move(other.host_);
  }
  return *this;
}

void Buffer::release() noexcept {
  if (!ctx_) return;
  if (!ctx_->has_device()) {
    host_.reset();
    allocation_ = {};
    return;
  }
  if (buffer_) {
    vkDestroyBuffer(ctx_->device(), buffer_, nullptr);
    count_destroyed(ObjectKind::Buffer);
  }
  buffer_ = VK_NULL_HANDLE;
  try {
    ctx_->memory().free(allocation_);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "[memory] error freeing buffer '%s': %s\n", name_.c_str(), e.what());
  }
  allocation_ = {};
}

VkDeviceAddress Buffer::device_address() const {
  if ((usage_ & VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT) == 0 || !ctx_ || !ctx_->has_feature_buffer_device_address())
    throw std::logic_error("buffer '" + name_ +
                           "' has no device address: create it with SHADER_DEVICE_ADDRESS usage on a device "
                           "with bufferDeviceAddress");
  if (!ctx_->has_device()) return 0;
  VkBufferDeviceAddressInfo info{VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO};
  info.buffer = buffer_;
  return vkGetBufferDeviceAddress(ctx_->device(), &info);
}

}  // namespace skyglass::core
