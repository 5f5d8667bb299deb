// "Model only what a scene requires" for the sky (docs/sky-skipping.md): on the
// fast sky path, when the previous frame showed no background, the frame graph
// classifies this frame's depth on the GPU ("sky_visibility") and runs the
// sky-view table conditionally on it. Checked through the compiled graph and the
// GPU's own predicate, against a renderer with the table forced on
// (FrameSettings::skip_hidden_sky = false) rendering the same frames.
#include "atmosphere_render_support.hpp"
#include "engine/core/context.hpp"
#include "engine/core/image.hpp"
#include "engine/core/transfer.hpp"
#include "engine/renderer/renderer.hpp"
#include "outdoor_scene.hpp"
#include "tests/support/vulkan_test.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace skyglass {
namespace {

using passes::atmosphere::SkyViewNode;
using passes::atmosphere::SkyVisibilityNode;
using test::look;

// Ground to 20 km, a wall at 200 m, and a closed 8 m box around the origin: from
// inside the box no pixel shows the background, from outside most do.
scene::Scene shed_scene() {
  scene::Scene s = test::outdoor_scene(20000.0f, {{200.0f, 40.0f, 20.0f, glm::vec3(0.6f, 0.3f, 0.1f)}});
  test::add_closed_box(s, glm::vec3(-4.0f, 0.001f, -4.0f), glm::vec3(4.0f, 4.0f, 4.0f), glm::vec3(0.5f));
  return s;
}

struct Shot {
  const char* name;
  glm::vec3 eye;
  float pitch, yaw;
  bool sees_sky;
};
// Inside the box at two heights (the sky view depends on the camera's altitude,
// so its texels differ between them), and outside looking away from the box.
constexpr Shot k_inside{"inside", {0.0f, 1.5f, 0.0f}, 5.0f, 0.0f, false};
constexpr Shot k_inside_up{"inside, 1 m up", {0.0f, 2.5f, 0.0f}, 30.0f, 40.0f, false};
constexpr Shot k_outside{"outside", {0.0f, 1.5f, 20.0f}, 3.0f, 180.0f, true};
constexpr Shot k_outside_up{"outside, 1 m up", {0.0f, 2.5f, 20.0f}, 10.0f, 150.0f, true};

bool ran(const renderer::Frame& f, const std::string& name) {
  return std::any_of(f.stats.passes.begin(), f.stats.passes.end(), [&](const auto& p) { return p.name == name; });
}

/// What the GPU did with the sky view this frame (nullptr: it was not conditional).
const rg::ConditionalPassStats* sky_view_condition(const renderer::Frame& f) {
  for (const rg::ConditionalPassStats& c : f.stats.conditional)
    if (c.name == SkyViewNode::k_pass_name) return &c;
  return nullptr;
}

bool any_background(const renderer::Frame& f) {
  return std::any_of(f.distance.begin(), f.distance.end(), [](float d) { return std::isinf(d); });
}

class SkySkippingTest : public test::VulkanTest {
 protected:
  void SetUp() override {
    test::VulkanTest::SetUp();
    if (!ctx().features().conditional_rendering) GTEST_SKIP() << "the device lacks VK_EXT_conditional_rendering";
    skipping_ = std::make_unique<renderer::Renderer>(ctx());
    forced_ = std::make_unique<renderer::Renderer>(ctx());
    skipping_->load_scene(shed_scene());
    forced_->load_scene(shed_scene());
    settings_ = test::atmosphere_settings(64, 36);
    settings_.sky_path = skyglass::SkyPath::Fast;
  }
  void TearDown() override {
    skipping_.reset();
    forced_.reset();
    test::VulkanTest::TearDown();
  }
  static scene::ViewSetup view(const Shot& s) { return look(s.eye, s.pitch, s.yaw, 70.0f, 16.0f / 9.0f); }
  renderer::Frame render(renderer::Renderer& r, const Shot& s, bool skip) {
    renderer::FrameSettings settings = settings_;
    settings.skip_hidden_sky = skip;
    return r.render(view(s), settings);
  }
  /// The same shot through both renderers; the images must be bit-identical.
  renderer::Frame render_both(const Shot& s) {
    const renderer::Frame forced = render(*forced_, s, false);
    renderer::Frame f = render(*skipping_, s, true);
    EXPECT_TRUE(forced.fast_sky && f.fast_sky) << s.name;
    EXPECT_FALSE(forced.sky_classified) << s.name;
    EXPECT_EQ(any_background(f), s.sees_sky) << s.name << ": the scene does not frame the shot as intended";
    EXPECT_EQ(f.radiance, forced.radiance) << s.name << ": skipping the sky changed the image";
    return f;
  }
  /// The sky-view table's texels as the last frame left them.
  std::vector<std::byte> sky_view_texels(const renderer::Renderer& r) {
    rg::ResourceState state;
    const core::Image* image = r.resources().persistent_image(SkyViewNode::table_id(), &state);
    EXPECT_NE(image, nullptr);
    return image ? core::read_image(ctx(), *image, state.layout) : std::vector<std::byte>{};
  }

  std::unique_ptr<renderer::Renderer> skipping_, forced_;
  renderer::FrameSettings settings_;
};

TEST_F(SkySkippingTest, UnderARoofTheSkyViewIsDiscardedOnTheGpu) {
  // 1: outside, first frame: classified, the sky is seen, the table runs.
  render_both(k_outside);
  // 2: inside, but the last frame showed the sky: the table runs outright, no classification.
  const renderer::Frame inside = render_both(k_inside);
  EXPECT_FALSE(inside.sky_classified);
  EXPECT_FALSE(ran(inside, SkyVisibilityNode::k_pass_name));
  EXPECT_TRUE(ran(inside, SkyViewNode::k_pass_name));
  EXPECT_EQ(sky_view_condition(inside), nullptr);
  const std::vector<std::byte> texels = sky_view_texels(*skipping_);
  const std::vector<std::byte> forced_texels = sky_view_texels(*forced_);
  EXPECT_EQ(texels, forced_texels);
  const std::optional<uint64_t> key = skipping_->resources().cache_key(SkyViewNode::cache_id());
  ASSERT_TRUE(key.has_value());

  // 3: inside, 1 m up (a new table key): classified; the predicate reads 0 and the
  // table's dispatch was discarded — its texels are those of frame 2.
  const renderer::Frame up = render_both(k_inside_up);
  EXPECT_TRUE(up.sky_classified);
  EXPECT_TRUE(ran(up, SkyVisibilityNode::k_pass_name));
  EXPECT_TRUE(ran(up, SkyViewNode::k_pass_name));  // in the graph, predicated
  const rg::ConditionalPassStats* condition = sky_view_condition(up);
  ASSERT_NE(condition, nullptr);
  EXPECT_EQ(condition->predicate, 0u);
  EXPECT_EQ(condition->outcome, rg::ConditionOutcome::Discarded);
  EXPECT_EQ(sky_view_texels(*skipping_), texels) << "the discarded dispatch wrote the table";
  // The forced renderer did write it: the check above could fail.
  EXPECT_NE(sky_view_texels(*forced_), forced_texels);
  // Discarded: the table still holds frame 2's contents, so frame 2's key stays.
  EXPECT_EQ(skipping_->resources().cache_key(SkyViewNode::cache_id()), key);
}

TEST_F(SkySkippingTest, ACameraThatSeesTheSkyGetsPredicateOneAndTheSameImage) {
  const renderer::Frame first = render_both(k_outside);
  EXPECT_TRUE(first.sky_classified);  // the first frame has no previous one to go by
  const rg::ConditionalPassStats* condition = sky_view_condition(first);
  ASSERT_NE(condition, nullptr);
  EXPECT_EQ(condition->predicate, 1u);
  EXPECT_EQ(condition->outcome, rg::ConditionOutcome::Ran);
  EXPECT_EQ(skipping_->resources().cache_key(SkyViewNode::cache_id()),
            forced_->resources().cache_key(SkyViewNode::cache_id()));
  // The last frame showed the sky: no classification, and the unchanged table stays cached.
  const renderer::Frame again = render_both(k_outside);
  EXPECT_FALSE(again.sky_classified);
  EXPECT_FALSE(ran(again, SkyVisibilityNode::k_pass_name));
  EXPECT_NE(std::find(again.stats.skipped.begin(), again.stats.skipped.end(), SkyViewNode::k_pass_name),
            again.stats.skipped.end());
}

TEST_F(SkySkippingTest, SkyNoSkySkySequenceIsCorrectEveryFrame) {
  struct Step {
    const Shot& shot;
    bool classified;
    rg::ConditionOutcome outcome;  ///< when classified
  };
  const Step steps[] = {
      {k_outside, true, rg::ConditionOutcome::Ran},          // first frame
      {k_inside, false, {}},                                 // the last frame had sky
      {k_inside_up, true, rg::ConditionOutcome::Discarded},  // proof: no background
      {k_outside_up, true, rg::ConditionOutcome::Ran},       // the last had none: classified, and sky found
      {k_inside, false, {}},
      {k_inside_up, true, rg::ConditionOutcome::Discarded},
      {k_outside, true, rg::ConditionOutcome::Ran},
  };
  for (const Step& step : steps) {
    const renderer::Frame f = render_both(step.shot);  // bit-identical to the forced renderer's frame
    EXPECT_EQ(f.sky_classified, step.classified) << step.shot.name;
    const rg::ConditionalPassStats* condition = sky_view_condition(f);
    if (step.classified && condition != nullptr)
      EXPECT_EQ(condition->outcome, step.outcome) << step.shot.name;
    else if (step.classified)
      ADD_FAILURE() << step.shot.name << ": the sky view was not conditional";
  }
}

// Conservative: one or two pixels of sky through a hole in the roof are found
// (every depth texel is read), so the table runs and the hole shows the sky.
TEST_F(SkySkippingTest, AFewPixelsOfSkyThroughAHoleInTheRoofAreFound) {
  scene::Scene s = test::outdoor_scene(20000.0f, {});
  test::add_closed_box(s, glm::vec3(-4.0f, 0.001f, -4.0f), glm::vec3(4.0f, 4.0f, 4.0f), glm::vec3(0.5f), 0.06f);
  skipping_->load_scene(s);
  forced_->load_scene(s);
  const Shot up{"looking up at the hole", {0.0f, 1.5f, 0.0f}, 89.0f, 0.0f, true};
  const renderer::Frame f = render_both(up);
  const size_t background =
      size_t(std::count_if(f.distance.begin(), f.distance.end(), [](float d) { return std::isinf(d); }));
  for (uint32_t y = 0; y < f.height; ++y)
    for (uint32_t x = 0; x < f.width; ++x)
      if (std::isinf(f.distance[size_t(y) * f.width + x])) std::printf("sky through the hole at pixel (%u, %u)\n", x, y);
  EXPECT_GE(background, 1u);
  EXPECT_LE(background, 9u) << "the hole should show only a few pixels of sky";
  EXPECT_TRUE(f.sky_classified);
  const rg::ConditionalPassStats* condition = sky_view_condition(f);
  ASSERT_NE(condition, nullptr);
  EXPECT_EQ(condition->outcome, rg::ConditionOutcome::Ran);
}

TEST_F(SkySkippingTest, TheGraphDumpShowsTheClassificationAndTheConditionalSkyView) {
  const std::string dot = skipping_->graph_dot(settings_);
  EXPECT_NE(dot.find("\"pass:sky_visibility\""), std::string::npos);
  EXPECT_NE(dot.find("peripheries=2, label=\"" ), std::string::npos) << dot;
  EXPECT_NE(dot.find("fast_sky.sky_view\\nif sky_visibility.predicate != 0"), std::string::npos) << dot;
  renderer::FrameSettings forced = settings_;
  forced.skip_hidden_sky = false;
  EXPECT_EQ(skipping_->graph_dot(forced).find("sky_visibility"), std::string::npos);
}

// The proof reads every pixel, so a frame with many pixels per sky-view texel does not pay for it.
TEST_F(SkySkippingTest, AFrameTooLargeForTheProofIncludesTheSkyViewOutright) {
  settings_.fast_sky.sky_skip_pixels_per_texel = 0;
  const renderer::Frame f = render_both(k_inside);
  EXPECT_FALSE(f.sky_classified);
  EXPECT_FALSE(ran(f, SkyVisibilityNode::k_pass_name));
  EXPECT_TRUE(ran(f, SkyViewNode::k_pass_name));
  EXPECT_EQ(skipping_->graph_dot(settings_).find("sky_visibility"), std::string::npos);
}

// Nothing to skip: the full path shades background pixels inside the lighting
// pass (none, no work), and without the atmosphere there is no sky at all.
TEST_F(SkySkippingTest, FullPathAndPlainModeHaveNoSkyNodes) {
  renderer::FrameSettings full = settings_;
  full.sky_path = skyglass::SkyPath::Full;
  for (const Shot& s : {k_inside, k_outside}) {
    const renderer::Frame f = skipping_->render(view(s), full);
    EXPECT_FALSE(f.sky_classified);
    EXPECT_FALSE(ran(f, SkyVisibilityNode::k_pass_name));
    EXPECT_FALSE(ran(f, SkyViewNode::k_pass_name));
  }
  renderer::FrameSettings plain = settings_;  // sky_path Fast is ignored without the atmosphere
  plain.lighting = renderer::LightingMode::Plain;
  const renderer::Frame f = skipping_->render(view(k_inside), plain);
  EXPECT_FALSE(f.sky_classified);
  for (const auto& p : f.stats.passes) {
    EXPECT_EQ(p.name.rfind("atmosphere.", 0), std::string::npos) << p.name;
    EXPECT_EQ(p.name.rfind("fast_sky.", 0), std::string::npos) << p.name;
    EXPECT_NE(p.name, SkyVisibilityNode::k_pass_name);
  }
  EXPECT_TRUE(f.stats.conditional.empty());
}

}  // namespace
}  // namespace skyglass
