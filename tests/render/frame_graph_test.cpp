// The renderer's real frame graph on lavapipe: which passes run, that physical
// transients are reused across frames, and that the Graphviz dump names them.
#include "engine/renderer/renderer.hpp"
#include "engine/scene/scene.hpp"
#include "engine/scene/view.hpp"
#include "tests/support/vulkan_test.hpp"

#include <gtest/gtest.h>

#include <memory>

namespace skyglass {
namespace {

// The Box model, loaded into a renderer, seen by the auto-framing camera at 64x48.
class FrameGraphTest : public test::VulkanTest {
 protected:
  void SetUp() override {
    test::VulkanTest::SetUp();
    box_ = scene::load_gltf(std::string(SKYGLASS_ASSET_DIR) + "/gltf/Box/glTF-Binary/Box.glb");
    renderer_ = std::make_unique<renderer::Renderer>(ctx());
    renderer_->load_scene(box_);
    settings_.width = 64;
    settings_.height = 48;
    view_ = scene::camera_view(scene::frame_bounds(box_.bounds, 0.8f, 64.0f / 48.0f), 64.0f / 48.0f);
  }
  void TearDown() override {
    renderer_.reset();
    test::VulkanTest::TearDown();
  }
  renderer::Frame render() { return renderer_->render(view_, settings_); }

  scene::Scene box_;
  std::unique_ptr<renderer::Renderer> renderer_;
  renderer::FrameSettings settings_;
  scene::ViewSetup view_;
};

TEST_F(FrameGraphTest, PlainFrameRunsItsPassesInOrder) {
  const renderer::Frame f = render();
  std::vector<std::string> names;
  for (const auto& p : f.stats.passes) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"gbuffer", "lighting", "exposure", "tonemap", "readback"}));
  EXPECT_TRUE(f.stats.culled.empty());
  EXPECT_GT(f.stats.transient_bytes, 0u);
}

TEST_F(FrameGraphTest, TransientsAreReusedWhileTheFrameShapeIsUnchanged) {
  render();
  const auto before = ctx().memory().stats();
  render();
  const auto after = ctx().memory().stats();
  EXPECT_EQ(before.allocation_count, after.allocation_count);
  EXPECT_EQ(before.used_bytes, after.used_bytes);
  // A new size rebuilds them (and frees the old ones).
  settings_.width = 32;
  render();
  EXPECT_LT(ctx().memory().stats().used_bytes, after.used_bytes);
}

TEST_F(FrameGraphTest, TimedFramesReportEveryPass) {
  settings_.time_each_pass = true;
  const renderer::Frame f = render();
  ASSERT_EQ(f.stats.passes.size(), 5u);
  double sum = 0;
  for (const auto& p : f.stats.passes) {
    EXPECT_GT(p.wall_ms, 0.0) << p.name;
    sum += p.wall_ms;
  }
  EXPECT_LE(sum, f.stats.frame_wall_ms);
}

TEST_F(FrameGraphTest, DotDumpNamesEveryPassAndResource) {
  const std::string dot = renderer_->graph_dot(settings_);
  EXPECT_EQ(dot.rfind("digraph", 0), 0u) << dot.substr(0, 80);
  for (const char* name : {"gbuffer", "lighting", "tonemap", "readback", "gbuffer.depth", "hdr", "ldr", "camera"})
    EXPECT_NE(dot.find(name), std::string::npos) << name;
}

}  // namespace
}  // namespace skyglass
