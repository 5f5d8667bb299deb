#pragma once
// A VkSampler. Anisotropic filtering is used only where the device enabled
// samplerAnisotropy (silently off elsewhere) and is clamped to the device limit.
#include <vulkan/vulkan_core.h>

namespace skyglass::core {

class Context;

/// The anisotropy a sampler asking for `requested` gets on this device: 1 (off)
/// without samplerAnisotropy or for requests <= 1, else min(requested, 16, limit).
float effective_anisotropy(const Context& ctx, float requested);

class Sampler {
 public:
  Sampler() = default;
  Sampler(Context& ctx, VkFilter mag, VkFilter min, VkSamplerMipmapMode mipmap,
          VkSamplerAddressMode u, VkSamplerAddressMode v, VkSamplerAddressMode w,
          float max_lod = VK_LOD_CLAMP_NONE, float max_anisotropy = 1.0f);
  /// A depth-comparison sampler (shadow maps: sampler2DShadow) with `filter`,
  /// clamp to edge and one mip level; a lookup returns 1 where the reference
  /// depth is <= the stored one.
  static Sampler comparison(Context& ctx, VkFilter filter);
  ~Sampler();
  Sampler(Sampler&& other) noexcept;
  Sampler& operator=(Sampler&& other) noexcept;
  Sampler(const Sampler&) = delete;
  Sampler& operator=(const Sampler&) = delete;

  VkSampler handle() const { return sampler_; }
  /// The anisotropy the sampler filters with: 1 = off (isotropic).
  float max_anisotropy() const { return max_anisotropy_; }

 private:
  void destroy() noexcept;

  VkDevice device_ = VK_NULL_HANDLE;
  VkSampler sampler_ = VK_NULL_HANDLE;
  float max_anisotropy_ = 1.0f;
};

}  // namespace skyglass::core
