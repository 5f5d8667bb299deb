#pragma once
// Which material features a G-buffer pipeline compiles in (specialization
// constants of gbuffer.frag). llvmpipe runs both sides of every branch, so a
// runtime "has this texture?" test still pays for sampling the 1x1 fallback,
// and a shader that may discard turns early depth testing off for every draw
// it serves. One pipeline per variant pays only for what a material uses and
// lets OPAQUE draws skip hidden fragments. The shader keeps its runtime tests,
// so the general variant (everything on) gives the same image for any draw.
#include "passes/draw_list.hpp"
#include "shaders/shared/gpu_types.hpp"

#include <cstdint>
#include <vector>

namespace skyglass::passes {

struct GbufferVariant {
  static constexpr uint32_t k_all_textures = (1u << MATERIAL_SLOT_COUNT) - 1u;
  uint32_t textures = k_all_textures;  ///< bit per MATERIAL_SLOT_* the shader may sample
  bool alpha_test = true;              ///< MASK: discard below the cutoff

  /// The smallest variant that draws `item` exactly as the general one does.
  static GbufferVariant of(const DrawItem& item) { return {item.texture_mask & k_all_textures, item.alpha_test}; }
  /// A distinct small integer per variant (pipeline cache key).
  uint32_t key() const { return textures | (alpha_test ? 1u << MATERIAL_SLOT_COUNT : 0u); }
  /// gbuffer.frag's constant_id 0, 1, ...
  std::vector<uint32_t> constants() const { return {textures, alpha_test ? 1u : 0u}; }
  bool operator==(const GbufferVariant&) const = default;
};

}  // namespace skyglass::passes
