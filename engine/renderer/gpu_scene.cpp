#include "engine/renderer/gpu_scene.hpp"

#include "engine/core/context.hpp"
#include "engine/core/transfer.hpp"
#include "shaders/shared/gpu_types.hpp"

#include <cstring>
#include <stdexcept>

namespace skyglass::renderer {
namespace {

VkFilter to_vk(scene::Filter f) { return f == scene::Filter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR; }

VkSamplerAddressMode to_vk(scene::Wrap w) {
  switch (w) {
    case scene::Wrap::ClampToEdge:
      return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case scene::Wrap::MirroredRepeat:
      return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    default:
      return VK_SAMPLER_ADDRESS_MODE_REPEAT;
  }
}

uint32_t mip_count(uint32_t w, uint32_t h) {
  uint32_t levels = 1;
  while ((w | h) >> levels) ++levels;
  return levels;
}

template <class T>
std::span<const std::byte> bytes_of(const std::vector<T>& v) {
  return std::as_bytes(std::span<const T>(v));
}

core::Buffer make_buffer(core::Context& ctx, std::span<const std::byte> data, VkBufferUsageFlags usage,
                         const std::string& name) {
  // Vulkan forbids zero-sized buffers; an empty table still gets one element.
  const VkDeviceSize size = std::max<VkDeviceSize>(data.size(), 16);
  core::Buffer buffer(ctx, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, core::MemoryUsage::DeviceLocal, name);
  if (!data.empty()) core::upload_buffer(ctx, buffer, data);
  return buffer;
}

}  // namespace

GpuScene::GpuScene(core::Context& ctx, const scene::Scene& scene) {
  if (scene.vertices.empty() || scene.indices.empty())
    throw std::runtime_error("scene '" + scene.source + "' has no geometry to draw");
  vertices_ = make_buffer(ctx, bytes_of(scene.vertices), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "scene.vertices");
  indices_ = make_buffer(ctx, bytes_of(scene.indices), VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "scene.indices");

  std::vector<gpu::MaterialData> materials;
  for (const scene::Material& m : scene.materials) {
    gpu::MaterialData g{};
    g.base_color_factor = m.base_color_factor;
    g.emissive_factor = glm::vec4(m.emissive_factor, 0.0f);
    const float mode = m.alpha_mode == scene::AlphaMode::Opaque ? 0.0f : m.alpha_mode == scene::AlphaMode::Mask ? 1.0f : 2.0f;
    g.params = glm::vec4(m.metallic_factor, m.roughness_factor, m.alpha_cutoff, mode);
    g.flags = glm::uvec4(m.base_color_texture.image >= 0 ? 1u : 0u, m.double_sided ? 1u : 0u, 0u, 0u);
    materials.push_back(g);
  }
  materials_ = make_buffer(ctx, bytes_of(materials), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "scene.materials");
  bytes_ = vertices_.size() + indices_.size() + materials_.size();

  // Base colour textures are sRGB-encoded (glTF 2.0 spec 3.9.2): sample them as sRGB.
  for (const scene::ImageData& image : scene.images) {
    core::ImageCreateInfo info;
    info.width = image.width;
    info.height = image.height;
    info.mip_levels = mip_count(image.width, image.height);
    info.format = VK_FORMAT_R8G8B8A8_SRGB;
    info.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    info.name = "texture." + image.name;
    auto texture = std::make_unique<core::Image>(ctx, info);
    core::upload_image(ctx, *texture, std::as_bytes(std::span<const uint8_t>(image.rgba8)),
                       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, true);
    bytes_ += uint64_t(image.width) * image.height * 4 * 4 / 3;
    textures_.push_back(std::move(texture));
  }
  {
    // Every sampler binding must hold a valid image (an unwritten one crashes lavapipe).
    core::ImageCreateInfo info;
    info.format = VK_FORMAT_R8G8B8A8_SRGB;
    info.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    info.name = "texture.white";
    auto white = std::make_unique<core::Image>(ctx, info);
    const uint8_t texel[4] = {255, 255, 255, 255};
    core::upload_image(ctx, *white, std::as_bytes(std::span<const uint8_t>(texel)),
                       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, false);
    textures_.push_back(std::move(white));
  }
  for (const scene::SamplerDesc& s : scene.samplers)
    samplers_.push_back(std::make_unique<core::Sampler>(
        ctx, to_vk(s.mag), to_vk(s.min),
        s.mip == scene::Filter::Nearest ? VK_SAMPLER_MIPMAP_MODE_NEAREST : VK_SAMPLER_MIPMAP_MODE_LINEAR,
        to_vk(s.wrap_u), to_vk(s.wrap_v), VK_SAMPLER_ADDRESS_MODE_REPEAT, s.mipmaps ? VK_LOD_CLAMP_NONE : 0.0f));
  samplers_.push_back(std::make_unique<core::Sampler>(ctx, VK_FILTER_LINEAR, VK_FILTER_LINEAR,
                                                      VK_SAMPLER_MIPMAP_MODE_LINEAR, VK_SAMPLER_ADDRESS_MODE_REPEAT,
                                                      VK_SAMPLER_ADDRESS_MODE_REPEAT, VK_SAMPLER_ADDRESS_MODE_REPEAT));

  for (const scene::Draw& draw : scene.draws) {
    const scene::Primitive& p = scene.primitives.at(draw.primitive);
    const scene::Material& m = scene.materials.at(p.material);
    if (m.alpha_mode == scene::AlphaMode::Blend) continue;  // transparency nodes draw these
    passes::DrawItem item;
    item.world = draw.world;
    item.first_index = p.first_index;
    item.index_count = p.index_count;
    item.vertex_offset = p.vertex_offset;
    item.material = p.material;
    item.flips_winding = draw.flips_winding;
    item.double_sided = m.double_sided;
    const scene::TextureRef& t = m.base_color_texture;
    const bool textured = t.image >= 0 && static_cast<size_t>(t.image) < scene.images.size();
    item.base_color_view = textured ? textures_[static_cast<size_t>(t.image)]->view() : textures_.back()->view();
    const bool sampled = t.sampler >= 0 && static_cast<size_t>(t.sampler) < scene.samplers.size();
    item.base_color_sampler = sampled ? samplers_[static_cast<size_t>(t.sampler)]->handle() : samplers_.back()->handle();
    opaque_.items.push_back(item);
  }
}

}  // namespace skyglass::renderer
