#pragma once
// The vertex layout of scene::Vertex as gbuffer.vert reads it: one place for
// every pass that draws scene geometry (G-buffer, transparency nodes).
#include "engine/core/pipeline.hpp"
#include "engine/scene/scene.hpp"
#include "shaders/shader_ids.hpp"

#include <cstddef>

namespace skyglass::passes {

inline void set_scene_vertex_input(core::GraphicsPipelineDesc& desc) {
  using scene::Vertex;
  const auto at = [](size_t offset) { return static_cast<uint32_t>(offset); };
  desc.vertex_shader = shaders::name(shaders::ShaderId::gbuffer_vert);
  desc.vertex_bindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  desc.vertex_attributes = {
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, at(offsetof(Vertex, position))},
      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, at(offsetof(Vertex, normal))},
      {2, 0, VK_FORMAT_R32G32_SFLOAT, at(offsetof(Vertex, uv))},
      {3, 0, VK_FORMAT_R32G32_SFLOAT, at(offsetof(Vertex, uv1))},
      {4, 0, VK_FORMAT_R32G32B32A32_SFLOAT, at(offsetof(Vertex, tangent))},
      {5, 0, VK_FORMAT_R32G32B32A32_SFLOAT, at(offsetof(Vertex, color))},
  };
}

}  // namespace skyglass::passes
