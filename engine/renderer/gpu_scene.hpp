#pragma once
// A loaded scene on the GPU: one vertex and one index buffer for all meshes, a
// material table, textures with mipmaps, and the draw list the G-buffer pass
// walks. Built once per scene load; immutable afterwards.
#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "engine/core/sampler.hpp"
#include "engine/scene/scene.hpp"
#include "passes/draw_list.hpp"

#include <memory>
#include <vector>

namespace skyglass::renderer {

class GpuScene {
 public:
  GpuScene(core::Context& ctx, const scene::Scene& scene);

  const core::Buffer& vertices() const { return vertices_; }
  const core::Buffer& indices() const { return indices_; }
  const core::Buffer& materials() const { return materials_; }
  const passes::DrawList& opaque_draws() const { return opaque_; }
  uint64_t bytes() const { return bytes_; }

 private:
  core::Buffer vertices_;
  core::Buffer indices_;
  core::Buffer materials_;
  std::vector<std::unique_ptr<core::Image>> textures_;  // scene images, then a white fallback
  std::vector<std::unique_ptr<core::Sampler>> samplers_;  // scene samplers, then the default
  passes::DrawList opaque_;
  uint64_t bytes_ = 0;
};

}  // namespace skyglass::renderer
