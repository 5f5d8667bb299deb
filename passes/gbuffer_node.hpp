#pragma once
// G-buffer pass: rasterizes the opaque (and alpha-masked) draws of a scene.
// Reads: camera uniforms, vertex/index/material buffers, material textures.
// Writes: depth (D32), base colour (RGBA8 sRGB), world normal (RGBA16F),
// material (RGBA8: metallic, roughness, occlusion, unlit) and emitted radiance
// (RGBA32F), the inputs of every deferred lighting mode. Normal maps,
// KHR_texture_transform and TEXCOORD_1 are resolved here, so lighting never
// sees a texture.
#include "engine/core/pipeline.hpp"
#include "passes/draw_list.hpp"
#include "passes/gbuffer_variant.hpp"
#include "rendergraph/graph.hpp"
#include "shaders/shared/bindings.hpp"

#include <map>

namespace skyglass::passes {

struct GbufferInputs {
  rg::BufferHandle camera;          ///< CameraUniforms
  rg::BufferHandle vertices;        ///< scene::Vertex array
  rg::BufferHandle indices;         ///< uint32 indices
  rg::BufferHandle materials;       ///< MaterialData array
  const DrawList* draws = nullptr;  ///< must outlive the frame's execution
  uint32_t width = 0;
  uint32_t height = 0;
  /// Draw each material with the pipeline variant of the features it uses
  /// (the image is the same; false: the general variant for every draw, to check that).
  bool material_variants = true;
};

struct GbufferOutputs {
  rg::ImageHandle depth;
  rg::ImageHandle albedo;
  rg::ImageHandle normal;
  rg::ImageHandle material;  ///< r metallic, g roughness, b occlusion (1 = none), a 1 = unlit
  rg::ImageHandle emissive;  ///< rgb emitted radiance (emissive x strength x texture; unlit: base colour)
};

class GbufferNode {
 public:
  static constexpr VkFormat k_depth_format = VK_FORMAT_D32_SFLOAT;
  static constexpr VkFormat k_albedo_format = VK_FORMAT_R8G8B8A8_SRGB;
  static constexpr VkFormat k_normal_format = VK_FORMAT_R16G16B16A16_SFLOAT;
  static constexpr VkFormat k_material_format = VK_FORMAT_R8G8B8A8_UNORM;
  // fp32: an unlit material's colour is its output radiance and must come out exactly.
  static constexpr VkFormat k_emissive_format = VK_FORMAT_R32G32B32A32_SFLOAT;
  /// Binding of MATERIAL_SLOT_BASE_COLOR; the other slots follow in order.
  static constexpr uint32_t k_first_texture_binding = SCENE_BINDING_TEXTURES;

  explicit GbufferNode(core::Context& ctx);
  GbufferOutputs add(rg::RenderGraph& graph, const GbufferInputs& in) const;
  /// The variant's pipeline, created on first use (a scene needs a handful).
  const core::Pipeline& pipeline(const GbufferVariant& variant) const;
  /// Pipeline variants created so far.
  size_t variant_count() const { return pipelines_.size(); }

 private:
  core::Context& ctx_;
  core::PipelineLayout layout_;
  mutable std::map<uint32_t, core::Pipeline> pipelines_;  ///< by GbufferVariant::key()
};

}  // namespace skyglass::passes
