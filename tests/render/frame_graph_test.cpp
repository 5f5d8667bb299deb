// The renderer's real frame graph on lavapipe: which passes run, that physical
// transients are reused across frames, and that the Graphviz dump names them.
#include "engine/renderer/renderer.hpp"
#include "engine/scene/scene.hpp"
#include "engine/scene/view.hpp"
#include "tests/support/vulkan_test.hpp"

#include <gtest/gtest.h>

namespace skyglass {
namespace {

class FrameGraphTest : public test::VulkanTest {
 protected:
  scene::Scene load_box() { return scene::load_gltf(std::string(SKYGLASS_ASSET_DIR) + "/gltf/Box/glTF-Binary/Box.glb"); }
};

TEST_F(FrameGraphTest, PlainFrameRunsItsPassesInOrder) {
  const scene::Scene s = load_box();
  renderer::Renderer r(ctx());
  r.load_scene(s);
  renderer::FrameSettings settings;
  settings.width = 64;
  settings.height = 48;
  const auto view = scene::camera_view(scene::frame_bounds(s.bounds, 0.8f, 64.0f / 48.0f), 64.0f / 48.0f);
  const renderer::Frame f = r.render(view, settings);
  std::vector<std::string> names;
  for (const auto& p : f.stats.passes) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"gbuffer", "lighting", "exposure", "tonemap", "readback"}));
  EXPECT_TRUE(f.stats.culled.empty());
  EXPECT_GT(f.stats.transient_bytes, 0u);
}

TEST_F(FrameGraphTest, TransientsAreReusedWhileTheFrameShapeIsUnchanged) {
  const scene::Scene s = load_box();
  renderer::Renderer r(ctx());
  r.load_scene(s);
  renderer::FrameSettings settings;
  settings.width = 64;
  settings.height = 48;
  const auto view = scene::camera_view(scene::frame_bounds(s.bounds, 0.8f, 64.0f / 48.0f), 64.0f / 48.0f);
  r.render(view, settings);
  const auto before = ctx().memory().stats();
  r.render(view, settings);
  const auto after = ctx().memory().stats();
  EXPECT_EQ(before.allocation_count, after.allocation_count);
  EXPECT_EQ(before.used_bytes, after.used_bytes);
  // A new size rebuilds them (and frees the old ones).
  settings.width = 32;
  r.render(view, settings);
  EXPECT_LT(ctx().memory().stats().used_bytes, after.used_bytes);
}

TEST_F(FrameGraphTest, TimedFramesReportEveryPass) {
  const scene::Scene s = load_box();
  renderer::Renderer r(ctx());
  r.load_scene(s);
  renderer::FrameSettings settings;
  settings.width = 64;
  settings.height = 48;
  settings.time_each_pass = true;
  const auto view = scene::camera_view(scene::frame_bounds(s.bounds, 0.8f, 64.0f / 48.0f), 64.0f / 48.0f);
  const renderer::Frame f = r.render(view, settings);
  ASSERT_EQ(f.stats.passes.size(), 5u);
  double sum = 0;
  for (const auto& p : f.stats.passes) {
    EXPECT_GT(p.wall_ms, 0.0) << p.name;
    sum += p.wall_ms;
  }
  EXPECT_LE(sum, f.stats.frame_wall_ms);
}

TEST_F(FrameGraphTest, DotDumpNamesEveryPassAndResource) {
  const scene::Scene s = load_box();
  renderer::Renderer r(ctx());
  r.load_scene(s);
  renderer::FrameSettings settings;
  settings.width = 64;
  settings.height = 48;
  const std::string dot = r.graph_dot(settings);
  EXPECT_EQ(dot.rfind("digraph", 0), 0u) << dot.substr(0, 80);
  for (const char* name : {"gbuffer", "lighting", "tonemap", "readback", "gbuffer.depth", "hdr", "ldr", "camera"})
    EXPECT_NE(dot.find(name), std::string::npos) << name;
}

}  // namespace
}  // namespace skyglass
