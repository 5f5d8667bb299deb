// Frustum culling of the G-buffer's draws: the draws outside the view are left
// out, and the frame is the same, bit for bit, as with every draw submitted.
#include "engine/renderer/renderer.hpp"
#include "tests/render/atmosphere_render_support.hpp"
#include "tests/render/outdoor_scene.hpp"
#include "tests/support/vulkan_test.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>

namespace skyglass {
namespace {

class FrustumCullingTest : public test::VulkanTest {
 protected:
  void SetUp() override {
    test::VulkanTest::SetUp();
    // A ground quad and walls 10 and 30 m north (in front of a camera looking
    // north) and, with negative distances, 10 and 30 m south (behind it).
    scene_ = test::outdoor_scene(200.0f, {{10.0f, 3.0f, 4.0f, {0.8f, 0.2f, 0.2f}},
                                          {30.0f, 8.0f, 6.0f, {0.2f, 0.8f, 0.2f}},
                                          {-10.0f, 3.0f, 4.0f, {0.2f, 0.2f, 0.8f}},
                                          {-30.0f, 8.0f, 6.0f, {0.8f, 0.8f, 0.2f}}});
    renderer_ = std::make_unique<renderer::Renderer>(ctx());
    renderer_->load_scene(scene_);
    settings_.width = 96;
    settings_.height = 54;
  }
  void TearDown() override {
    renderer_.reset();
    test::VulkanTest::TearDown();
  }
  renderer::Frame render(const scene::ViewSetup& view, bool culling) {
    settings_.frustum_culling = culling;
    return renderer_->render(view, settings_);
  }
  static void expect_identical(const renderer::Frame& a, const renderer::Frame& b) {
    ASSERT_EQ(a.radiance.size(), b.radiance.size());
    EXPECT_EQ(std::memcmp(a.radiance.data(), b.radiance.data(), a.radiance.size() * sizeof(float)), 0);
    EXPECT_EQ(std::memcmp(a.distance.data(), b.distance.data(), a.distance.size() * sizeof(float)), 0);
    EXPECT_EQ(a.ldr, b.ldr);
  }

  scene::Scene scene_;
  std::unique_ptr<renderer::Renderer> renderer_;
  renderer::FrameSettings settings_;
};

TEST_F(FrustumCullingTest, DrawsBehindTheCameraAreLeftOutAndTheFrameIsUnchanged) {
  const scene::ViewSetup north = test::look({0.0f, 1.5f, 0.0f}, 5.0f, 0.0f, 60.0f, 96.0f / 54.0f);
  const renderer::Frame culled = render(north, true), all = render(north, false);
  EXPECT_EQ(culled.opaque_draws, 5u);
  EXPECT_EQ(all.opaque_draws_drawn, 5u);
  EXPECT_EQ(culled.opaque_draws_drawn, 3u) << "the ground and the two walls in front";
  expect_identical(culled, all);
  // The walls in front are in the picture (not a frame that culled everything).
  uint32_t near_pixels = 0;
  for (float d : culled.distance) near_pixels += d < 35.0f;
  EXPECT_GT(near_pixels, 0u);
}

TEST_F(FrustumCullingTest, TurningAroundSwapsTheDrawnWalls) {
  const scene::ViewSetup south = test::look({0.0f, 1.5f, 0.0f}, 5.0f, 180.0f, 60.0f, 96.0f / 54.0f);
  const renderer::Frame culled = render(south, true), all = render(south, false);
  EXPECT_EQ(culled.opaque_draws_drawn, 3u) << "the ground and the two walls behind the first camera";
  expect_identical(culled, all);
  // Looking (nearly) straight down from 1 km sees only the ground: the walls are outside a narrow view.
  const scene::ViewSetup down = test::look({0.0f, 1000.0f, -100.0f}, -89.0f, 0.0f, 2.0f, 96.0f / 54.0f);
  const renderer::Frame ground = render(down, true), ground_all = render(down, false);
  EXPECT_EQ(ground.opaque_draws_drawn, 1u);
  expect_identical(ground, ground_all);
}

}  // namespace
}  // namespace skyglass
