#pragma once
// A VkSampler. Anisotropy is used only where the device enabled samplerAnisotropy
// (silently off elsewhere, e.g. some software drivers) and is clamped to the limit.
#include <vulkan/vulkan_core.h>

namespace skyglass::core {

class Context;

class Sampler {
 public:
  Sampler() = default;
  Sampler(Context& ctx, VkFilter mag, VkFilter min, VkSamplerMipmapMode mipmap,
          VkSamplerAddressMode u, VkSamplerAddressMode v, VkSamplerAddressMode w,
          float max_lod = VK_LOD_CLAMP_NONE, bool anisotropy = false);
  ~Sampler();
  Sampler(Sampler&& other) noexcept;
  Sampler& operator=(Sampler&& other) noexcept;
  Sampler(const Sampler&) = delete;
  Sampler& operator=(const Sampler&) = delete;

  VkSampler handle() const { return sampler_; }

 private:
  void destroy() noexcept;

  VkDevice device_ = VK_NULL_HANDLE;
  VkSampler sampler_ = VK_NULL_HANDLE;
};

}  // namespace skyglass::core
