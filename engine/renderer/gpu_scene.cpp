#include "engine/renderer/gpu_scene.hpp"

#include "engine/core/context.hpp"
#include "engine/core/driver_quirks.hpp"
#include "engine/core/transfer.hpp"
#include "engine/scene/large_triangles.hpp"
#include "shaders/shared/gpu_types.hpp"

#include <cstring>
#include <optional>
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

bool srgb_slot(uint32_t slot) { return slot == MATERIAL_SLOT_BASE_COLOR || slot == MATERIAL_SLOT_EMISSIVE; }

gpu::MaterialData material_data(const scene::Material& m) {
  gpu::MaterialData g{};
  g.base_color_factor = m.base_color_factor;
  g.emissive_factor = glm::vec4(m.emissive_factor * m.emissive_strength, 0.0f);
  const float mode = m.alpha_mode == scene::AlphaMode::Opaque ? 0.0f : m.alpha_mode == scene::AlphaMode::Mask ? 1.0f : 2.0f;
  g.params = glm::vec4(m.metallic_factor, m.roughness_factor, m.alpha_cutoff, mode);
  // w: the MASK cutoff a transmission material keeps as BLEND (0 = none).
  g.params2 = glm::vec4(m.normal_scale, m.occlusion_strength, m.transmission,
                        m.mask_cutoff_in_blend ? m.alpha_cutoff : 0.0f);
  const scene::TextureRef* slots[MATERIAL_SLOT_COUNT] = {&m.base_color_texture, &m.metallic_roughness_texture,
                                                         &m.normal_texture, &m.occlusion_texture,
                                                         &m.emissive_texture};
  uint32_t textured = 0, uv1 = 0;
  for (uint32_t slot = 0; slot < MATERIAL_SLOT_COUNT; ++slot) {
    const scene::TextureRef& t = *slots[slot];
    if (t.image >= 0) textured |= 1u << slot;
    if (t.texcoord == 1) uv1 |= 1u << slot;
    glm::vec3 row0, row1;
    t.transform_rows(row0, row1);
    g.uv_transform[2 * slot] = glm::vec4(row0, 0.0f);
    g.uv_transform[2 * slot + 1] = glm::vec4(row1, 0.0f);
  }
  g.flags = glm::uvec4(textured, m.double_sided ? 1u : 0u, uv1, m.unlit ? 1u : 0u);
  return g;
}

}  // namespace

float default_anisotropy(const core::Context& ctx) {
  if (core::driver_quirks(ctx.info()).noisy_anisotropic_magnification) return 1.0f;
  return core::effective_anisotropy(ctx, 16.0f);
}

GpuScene::GpuScene(core::Context& ctx, const scene::Scene& scene, const TextureFiltering& requested)
    : ctx_(ctx) {
  TextureFiltering filtering = requested;
  if (!(filtering.max_anisotropy > 0.0f)) filtering.max_anisotropy = default_anisotropy(ctx);
  if (scene.vertices.empty() || scene.indices.empty())
    throw std::runtime_error("scene '" + scene.source + "' has no geometry to draw");
  // Kilometre-sized triangles (ground and terrain tiles) are uploaded split
  // (engine/scene/large_triangles.hpp); other geometry as it is.
  const std::optional<scene::SplitGeometry> split = scene::split_large_triangles(scene);
  const std::vector<scene::Primitive>& primitives = split ? split->primitives : scene.primitives;
  vertices_ = make_buffer(ctx, bytes_of(split ? split->vertices : scene.vertices), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                          "scene.vertices");
  indices_ = make_buffer(ctx, bytes_of(split ? split->indices : scene.indices), VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                         "scene.indices");

  std::vector<gpu::MaterialData> materials;
  materials.reserve(scene.materials.size());
  for (const scene::Material& m : scene.materials) materials.push_back(material_data(m));
  materials_ = make_buffer(ctx, bytes_of(materials), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "scene.materials");
  bytes_ = vertices_.size() + indices_.size() + materials_.size();

  // Fallbacks for empty slots: every sampler binding must hold a valid image.
  const uint8_t white[4] = {255, 255, 255, 255};
  const uint8_t flat_normal[4] = {128, 128, 255, 255};  // tangent-space +Z
  white_ = make_texture(white, 1, 1, VK_FORMAT_R8G8B8A8_UNORM, "texture.white");
  flat_normal_ = make_texture(flat_normal, 1, 1, VK_FORMAT_R8G8B8A8_UNORM, "texture.flat_normal");

  // Trilinear wherever the file allows mipmaps, anisotropic on top of it. A
  // sampler the file made NEAREST or mip-less stays exactly as the file says.
  for (const scene::SamplerDesc& sd : scene.samplers) {
    const bool trilinear = sd.min == scene::Filter::Linear && sd.mipmaps && sd.mip == scene::Filter::Linear;
    samplers_.push_back(std::make_unique<core::Sampler>(
        ctx, to_vk(sd.mag), to_vk(sd.min),
        sd.mip == scene::Filter::Nearest ? VK_SAMPLER_MIPMAP_MODE_NEAREST : VK_SAMPLER_MIPMAP_MODE_LINEAR,
        to_vk(sd.wrap_u), to_vk(sd.wrap_v), VK_SAMPLER_ADDRESS_MODE_REPEAT, sd.mipmaps ? VK_LOD_CLAMP_NONE : 0.0f,
        trilinear ? filtering.max_anisotropy : 1.0f));
  }
  samplers_.push_back(std::make_unique<core::Sampler>(
      ctx, VK_FILTER_LINEAR, VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_LINEAR, VK_SAMPLER_ADDRESS_MODE_REPEAT,
      VK_SAMPLER_ADDRESS_MODE_REPEAT, VK_SAMPLER_ADDRESS_MODE_REPEAT, VK_LOD_CLAMP_NONE, filtering.max_anisotropy));

  for (const scene::Draw& draw : scene.draws) {
    const scene::Primitive& p = primitives.at(draw.primitive);
    const scene::Material& m = scene.materials.at(p.material);
    passes::DrawItem item;
    item.world = draw.world;
    item.first_index = p.first_index;
    item.index_count = p.index_count;
    item.vertex_offset = p.vertex_offset;
    item.material = p.material;
    item.flips_winding = draw.flips_winding;
    item.double_sided = m.double_sided;
    item.world_center = glm::vec3(draw.world * glm::vec4(p.bounds.center(), 1.0f));
    item.world_bounds = p.bounds.transformed(draw.world);
    const scene::TextureRef* slots[passes::DrawItem::k_texture_slots] = {
        &m.base_color_texture, &m.metallic_roughness_texture, &m.normal_texture, &m.occlusion_texture,
        &m.emissive_texture};
    item.texture_mask = 0;
    item.alpha_test = m.alpha_mode == scene::AlphaMode::Mask;
    for (uint32_t slot = 0; slot < passes::DrawItem::k_texture_slots; ++slot) {
      const scene::TextureRef& t = *slots[slot];
      if (t.image >= 0 && static_cast<size_t>(t.image) < scene.images.size()) item.texture_mask |= 1u << slot;
      item.texture_views[slot] = texture_view(scene, t.image, srgb_slot(slot), slot == MATERIAL_SLOT_NORMAL);
      const bool sampled = t.sampler >= 0 && static_cast<size_t>(t.sampler) < scene.samplers.size();
      item.texture_samplers[slot] =
          sampled ? samplers_[static_cast<size_t>(t.sampler)]->handle() : samplers_.back()->handle();
    }
    // OPAQUE and MASK go through the G-buffer; BLEND (and transmission, see
    // scene::Material::transmission) is left for the transparency nodes.
    (m.alpha_mode == scene::AlphaMode::Blend ? blend_ : opaque_).items.push_back(item);
    if (m.alpha_mode != scene::AlphaMode::Blend) caster_bounds_.extend(item.world_bounds);
  }
}

core::Image GpuScene::make_texture(const uint8_t* rgba8, uint32_t width, uint32_t height, VkFormat format,
                                   const std::string& name) {
  core::ImageCreateInfo info;
  info.width = width;
  info.height = height;
  info.mip_levels = core::full_mip_count(width, height);
  info.format = format;
  info.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  info.name = name;
  core::Image image(ctx_, info);
  core::upload_image(ctx_, image, std::as_bytes(std::span<const uint8_t>(rgba8, size_t(width) * height * 4)),
                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, info.mip_levels > 1);
  bytes_ += uint64_t(width) * height * 4 * 4 / 3;
  return image;
}

VkImageView GpuScene::texture_view(const scene::Scene& scene, int32_t image, bool srgb, bool normal_slot) {
  if (image < 0 || static_cast<size_t>(image) >= scene.images.size())
    return normal_slot ? flat_normal_.view() : white_.view();
  // glTF 3.9: base colour and emissive textures are sRGB-encoded, the others
  // linear. One image may serve both kinds of slot, so each (image, encoding)
  // pair is uploaded on first use.
  const auto key = std::make_pair(image, srgb);
  if (const auto it = textures_.find(key); it != textures_.end()) return it->second->view();
  const scene::ImageData& data = scene.images[static_cast<size_t>(image)];
  auto texture = std::make_unique<core::Image>(
      make_texture(data.rgba8.data(), data.width, data.height,
                   srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM,
                   "texture." + data.name + (srgb ? ".srgb" : ".linear")));
  const VkImageView view = texture->view();
  textures_.emplace(key, std::move(texture));
  return view;
}

}  // namespace skyglass::renderer
