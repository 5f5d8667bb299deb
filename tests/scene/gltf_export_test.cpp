// write_untextured_gltf(): a procedural scene written and loaded back is the
// same scene (what the benchmarks rely on to hand layer stacks to the Engine).
#include "engine/scene/gltf_export.hpp"
#include "engine/scene/layer_stack.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

namespace {

using namespace skyglass::scene;

glm::vec3 world_position(const Scene& s, const Draw& d, uint32_t corner) {
  const Primitive& p = s.primitives[d.primitive];
  return glm::vec3(d.world * glm::vec4(s.vertices[size_t(p.vertex_offset) + corner].position, 1.0f));
}

TEST(GltfExport, ALayerStackLoadsBackAsTheSameScene) {
  const std::vector<Layer> layers = test_layers(5, 0.4f);
  const Scene written = layer_stack(layers, {3, 0, 4, 1, 2});
  const auto path =
      std::filesystem::temp_directory_path() / ("skyglass-export-" + std::to_string(::getpid()) + ".gltf");
  write_untextured_gltf(written, path);
  const Scene read = load_gltf(path);
  std::filesystem::remove(path);

  ASSERT_EQ(read.materials.size(), written.materials.size());
  for (size_t i = 0; i < read.materials.size(); ++i) {
    EXPECT_EQ(read.materials[i].base_color_factor, written.materials[i].base_color_factor) << i;  // HDR kept
    EXPECT_EQ(read.materials[i].alpha_mode, AlphaMode::Blend);
    EXPECT_TRUE(read.materials[i].unlit);
    EXPECT_TRUE(read.materials[i].double_sided);
  }
  ASSERT_EQ(read.draws.size(), written.draws.size());
  for (size_t d = 0; d < read.draws.size(); ++d) {
    // Draw order and materials survive, and every corner lands where it was.
    EXPECT_EQ(read.primitives[read.draws[d].primitive].material,
              written.primitives[written.draws[d].primitive].material);
    ASSERT_EQ(read.primitives[read.draws[d].primitive].index_count, 6u);
    for (uint32_t corner = 0; corner < 4; ++corner)
      EXPECT_EQ(world_position(read, read.draws[d], corner), world_position(written, written.draws[d], corner));
  }
  EXPECT_EQ(read.bounds.min, written.bounds.min);
  EXPECT_EQ(read.bounds.max, written.bounds.max);
}

TEST(GltfExport, RefusesTexturedScenes) {
  Scene s = layer_stack(test_layers(1, 0.5f), {0});
  s.materials[0].base_color_texture.image = 0;
  EXPECT_THROW(write_untextured_gltf(s, std::filesystem::temp_directory_path() / "never-written.gltf"),
               std::invalid_argument);
}

}  // namespace
