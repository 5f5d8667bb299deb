#include "engine/core/sampler.hpp"

#include <algorithm>
#include <utility>

#include "engine/core/context.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/object_counts.hpp"

namespace skyglass::core {

void Sampler::destroy() noexcept {
  if (!sampler_) return;
  vkDestroySampler(device_, sampler_, nullptr);
  count_destroyed(ObjectKind::Sampler);
  sampler_ = VK_NULL_HANDLE;
}

Sampler::Sampler(Context& ctx, VkFilter mag, VkFilter min, VkSamplerMipmapMode mipmap,
                 VkSamplerAddressMode u, VkSamplerAddressMode v, VkSamplerAddressMode w,
                 float max_lod, float max_anisotropy)
    : device_(ctx.device()) {
  VkSamplerCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO;
  info.magFilter = mag;
  info.minFilter = min;
  info.mipmapMode = mipmap;
  info.addressModeU = u;
  info.addressModeV = v;
  info.addressModeW = w;
  info.minLod = 0.0f;
  info.maxLod = max_lod;
  info.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
  const float anisotropy = effective_anisotropy(ctx, max_anisotropy);
  if (anisotropy > 1.0f) {
    info.anisotropyEnable = VK_TRUE;
    info.maxAnisotropy = anisotropy;
  }
  max_anisotropy_ = anisotropy;
  if (!ctx.has_device()) return;  // NoDevice: a description
  vk_check(vkCreateSampler(device_, &info, nullptr, &sampler_), "vkCreateSampler");
  count_created(ObjectKind::Sampler);
}

Sampler Sampler::comparison(Context& ctx, VkFilter filter) {
  Sampler s;
  s.device_ = ctx.device();
  VkSamplerCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO;
  info.magFilter = filter;
  info.minFilter = filter;
  info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  info.maxLod = 0.0f;
  info.compareEnable = VK_TRUE;
  info.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
  info.borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE;
  if (!ctx.has_device()) return s;  // NoDevice: a description
  vk_check(vkCreateSampler(s.device_, &info, nullptr, &s.sampler_), "vkCreateSampler");
  count_created(ObjectKind::Sampler);
  return s;
}

float effective_anisotropy(const Context& ctx, float requested) {
  if (!ctx.features().sampler_anisotropy || !(requested > 1.0f)) return 1.0f;  // NaN too
  return std::min({requested, 16.0f, ctx.limits().maxSamplerAnisotropy});
}

Sampler::~Sampler() {
  destroy();
}

Sampler::Sampler(Sampler&& other) noexcept
    : device_(other.device_),
      sampler_(std::exchange(other.sampler_, VK_NULL_HANDLE)),
      max_anisotropy_(other.max_anisotropy_) {}

Sampler& Sampler::operator=(Sampler&& other) noexcept {
  if (this != &other) {
    destroy();
    device_ = other.device_;
    sampler_ = std::exchange(other.sampler_, VK_NULL_HANDLE);
    max_anisotropy_ = other.max_anisotropy_;
  }
  return *this;
}

}  // namespace skyglass::core
