#pragma once
// The geometry a geometry pass draws: one entry per draw (transform, index
// range, material and its textures). Built by the renderer from a loaded
// scene (one list for OPAQUE + MASK, one for BLEND); passes only read it.
#include "engine/scene/aabb.hpp"

#include <glm/glm.hpp>
#include <vulkan/vulkan_core.h>

#include <array>
#include <cstdint>
#include <vector>

namespace skyglass::passes {

struct DrawItem {
  glm::mat4 world{1.0f};
  uint32_t first_index = 0;
  uint32_t index_count = 0;
  int32_t vertex_offset = 0;
  uint32_t material = 0;
  bool flips_winding = false;  ///< mirrored transform: front faces are clockwise
  bool double_sided = false;   ///< no back-face culling
  /// Centre of the draw's world-space bounds: the forward technique's sort key.
  glm::vec3 world_center{0.0f};
  /// World-space bounds of the draw: frustum culling tests them.
  scene::Aabb world_bounds;
  /// One texture per material slot (MATERIAL_SLOT_* in shaders/shared/gpu_types.h:
  /// base colour, metallic-roughness, normal, occlusion, emissive). Always
  /// valid: a slot without a texture holds a 1x1 fallback (white, or a flat
  /// normal), because an unwritten sampler binding crashes lavapipe.
  static constexpr uint32_t k_texture_slots = 5;
  std::array<VkImageView, k_texture_slots> texture_views{};
  std::array<VkSampler, k_texture_slots> texture_samplers{};
  /// Bit per slot whose texture is the material's own (not a fallback), and
  /// whether the material is alphaMode MASK: the G-buffer picks its pipeline
  /// variant from these (passes/gbuffer_variant.hpp). The defaults ask for
  /// every feature, which is right for any material.
  uint32_t texture_mask = (1u << k_texture_slots) - 1u;
  bool alpha_test = true;
};

struct DrawList {
  std::vector<DrawItem> items;
  /// Sum of index_count / 3 over the items.
  uint64_t triangles() const {
    uint64_t n = 0;
    for (const DrawItem& i : items) n += i.index_count / 3;
    return n;
  }
};

}  // namespace skyglass::passes
