#pragma once
// The part every transparency technique shares: pipelines that draw the BLEND
// draws with shaders/transparency/transparent_surface.glsl (one per lighting
// mode and sky path), the resources those draws read, and the draw loop. Techniques differ
// in their fragment shader's output, attachments and blending.
#include "engine/core/pipeline.hpp"
#include "passes/transparency/transparency.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/bindings.hpp"

#include <functional>
#include <span>
#include <string>
#include <vector>

namespace skyglass::rg {
class PassBuilder;
class PassContext;
}  // namespace skyglass::rg

namespace skyglass::passes {

/// A technique's fragment shader per lighting mode and sky path: the _plain,
/// _atmosphere and _atmosphere_fast variants of one source (shaders/CMakeLists.txt).
struct TransparentShaders {
  shaders::ShaderId plain, atmosphere, atmosphere_fast;
};

struct TransparentGeometryDesc {
  std::string name;  ///< pipeline names: name + ".plain" / ".atmosphere" / ".atmosphere_fast"
  TransparentShaders fragment_shaders;
  std::vector<VkFormat> color_formats;
  std::vector<VkPipelineColorBlendAttachmentState> blend;
  /// The technique's own bindings, from TRANSPARENT_BINDING_FIRST_EXTRA on (fragment stage).
  std::vector<core::DescriptorBinding> extra_bindings;
  /// Test and write the depth attachment (a technique's own depth); false: test
  /// only, against the opaque depth.
  bool depth_write = false;
};

class TransparentGeometry {
 public:
  TransparentGeometry(core::Context& ctx, const TransparentGeometryDesc& desc);

  /// Declares every read of the draws (scene buffers, lighting, LUTs) and
  /// `in.depth` as a read-only depth attachment (written with depth_write).
  /// Returns the inputs with the handles the pass may use.
  TransparencyInputs declare(rg::PassBuilder& b, const TransparencyInputs& in) const;

  /// Begins rendering into `colors` with the opaque depth (test only, no write),
  /// binds the pipeline of the inputs' lighting mode and draws the BLEND draws in
  /// `order` (indices into the draw list). `extra` writes the technique's bindings;
  /// `draw_words`, when given, holds one DrawConstants.material.z per draw index.
  void draw(rg::PassContext& pc, const TransparencyInputs& in, std::span<const VkRenderingAttachmentInfo> colors,
            std::span<const uint32_t> order, const std::function<void(core::DescriptorWriter&)>& extra,
            std::span<const uint32_t> draw_words = {}) const;

 private:
  bool depth_write_ = false;
  // One per lighting configuration: the fast sky path reads the froxels, the
  // full path the scattering tables (LightingLayout).
  core::PipelineLayout plain_layout_, atmosphere_layout_, atmosphere_fast_layout_;
  core::Pipeline plain_, atmosphere_, atmosphere_fast_;
};

/// 0, 1, ..., n - 1: the scene's draw order.
std::vector<uint32_t> scene_order(const DrawList& draws);

}  // namespace skyglass::passes
