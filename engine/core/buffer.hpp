#pragma once
// A VkBuffer with its memory from the context's allocator, destroyed with it.
// On a NoDevice context it is a description (size, usage, name) with no VkBuffer;
// Upload and Readback buffers are then backed by host memory, so code that fills
// them runs unchanged.
#include <vulkan/vulkan_core.h>

#include <memory>
#include <string>

#include "engine/core/memory.hpp"

namespace skyglass::core {

class Context;

class Buffer {
 public:
  Buffer() = default;
  /// Throws std::invalid_argument naming the buffer for size 0; allocation errors name it too.
  Buffer(Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUsage memory,
         std::string name);
  ~Buffer();
  Buffer(Buffer&& other) noexcept;
  Buffer& operator=(Buffer&& other) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  VkBuffer handle() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  VkBufferUsageFlags usage() const { return usage_; }
  /// Persistently mapped pointer for Upload/Readback buffers (coherent); null for DeviceLocal.
  void* mapped() const { return allocation_.mapped; }
  const Allocation& allocation() const { return allocation_; }
  const std::string& name() const { return name_; }
  /// GPU address for GL_EXT_buffer_reference. Needs the bufferDeviceAddress feature and
  /// VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT; throws std::logic_error naming the buffer otherwise.
  VkDeviceAddress device_address() const;

 private:
  void release() noexcept;

  Context* ctx_ = nullptr;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  VkBufferUsageFlags usage_ = 0;
  Allocation allocation_;
  std::string name_;
  std::unique_ptr<std::byte[]> host_;  ///< NoDevice: the memory mapped() points to
};

}  // namespace skyglass::core
