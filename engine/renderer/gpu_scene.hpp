#pragma once
// A loaded scene on the GPU: one vertex and one index buffer for all meshes, a
// material table, textures with mipmaps, and the draw list the G-buffer pass
// walks. Built once per scene load; immutable afterwards. Textures are
// uploaded with full mip chains, as sRGB for base colour and emissive slots
// and linear (UNORM) for metallic-roughness, normal and occlusion.
#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "engine/core/sampler.hpp"
#include "engine/scene/scene.hpp"
#include "passes/draw_list.hpp"

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace skyglass::renderer {

/// How material textures are filtered (trilinear with full mip chains always).
struct TextureFiltering {
  /// Anisotropic filtering: up to this many samples along a footprint's long
  /// axis, for samplers the file leaves trilinear; 1 = off. Clamped to the
  /// device's limit and to 16; off where the device lacks samplerAnisotropy.
  /// 0 = the device's default (default_anisotropy()).
  float max_anisotropy = 0.0f;
  friend bool operator==(const TextureFiltering&, const TextureFiltering&) = default;
};

/// The anisotropy material textures get by default on this device: its maximum
/// up to 16, except where its anisotropic filter is known to be defective
/// (core::DriverQuirks::noisy_anisotropic_magnification): there it is 1 (off)
/// unless the caller asks for more.
float default_anisotropy(const core::Context& ctx);

class GpuScene {
 public:
  GpuScene(core::Context& ctx, const scene::Scene& scene, const TextureFiltering& filtering = {});

  const core::Buffer& vertices() const { return vertices_; }
  const core::Buffer& indices() const { return indices_; }
  const core::Buffer& materials() const { return materials_; }
  /// OPAQUE and MASK draws, for the G-buffer.
  const passes::DrawList& opaque_draws() const { return opaque_; }
  /// BLEND draws (including transmission materials), for a transparency pass.
  const passes::DrawList& blend_draws() const { return blend_; }
  /// World bounds of the opaque and MASK draws: what casts the sun's shadow.
  const scene::Aabb& caster_bounds() const { return caster_bounds_; }
  uint64_t bytes() const { return bytes_; }
  /// The anisotropy trilinear material samplers got on this device (1 = off).
  float max_anisotropy() const { return samplers_.back()->max_anisotropy(); }

 private:
  core::Image make_texture(const uint8_t* rgba8, uint32_t width, uint32_t height, VkFormat format,
                           const std::string& name);
  VkImageView texture_view(const scene::Scene& scene, int32_t image, bool srgb, bool normal_slot);

  core::Context& ctx_;
  core::Buffer vertices_;
  core::Buffer indices_;
  core::Buffer materials_;
  core::Image white_, flat_normal_;
  std::map<std::pair<int32_t, bool>, std::unique_ptr<core::Image>> textures_;  // (image, sRGB) -> texture
  std::vector<std::unique_ptr<core::Sampler>> samplers_;  // scene samplers, then the default
  passes::DrawList opaque_;
  passes::DrawList blend_;
  scene::Aabb caster_bounds_;
  uint64_t bytes_ = 0;
};

}  // namespace skyglass::renderer
