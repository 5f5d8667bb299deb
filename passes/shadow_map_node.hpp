#pragma once
// The sun's cascaded shadow map: one depth-only pass per drawn cascade
// ("shadow.cascade<i>"), each drawing the scene's opaque and MASK casters into
// its column of one D32 atlas (cascades side by side, resolution x resolution
// each). The first drawn cascade clears the whole atlas; MASK materials cut out
// (shadow_caster.frag). BLEND surfaces cast no shadow (docs/shadows.md).
// Reads: the shadow uniforms (passes/shadow_cascades.hpp) and the scene buffers.
// Writes: the atlas, which the lighting environment lends every lighting node.
#include "engine/core/pipeline.hpp"
#include "passes/draw_list.hpp"
#include "passes/shadow_cascades.hpp"
#include "rendergraph/graph.hpp"

namespace skyglass::passes {

struct ShadowMapInputs {
  rg::BufferHandle shadow;    ///< ShadowUniforms of `cascades`
  rg::BufferHandle vertices;  ///< scene::Vertex array
  rg::BufferHandle indices;
  rg::BufferHandle materials;                ///< MaterialData array
  const DrawList* casters = nullptr;         ///< every opaque and MASK draw; must outlive the frame
  const ShadowCascades* cascades = nullptr;  ///< must outlive the frame
  uint32_t resolution = 0;                   ///< texels per cascade side
};

class ShadowMapNode {
 public:
  static constexpr VkFormat k_format = VK_FORMAT_D32_SFLOAT;

  explicit ShadowMapNode(core::Context& ctx);
  /// Adds a pass per drawn cascade; returns the atlas (invalid when none is drawn).
  rg::ImageHandle add(rg::RenderGraph& graph, const ShadowMapInputs& in) const;

 private:
  core::PipelineLayout layout_;
  core::Pipeline opaque_, masked_;
};

}  // namespace skyglass::passes
