// The parts of skyglass::Engine the repository's own apps (CLI, samples,
// benchmarks) need beyond a rig's render loop: changing options on a running
// Engine, the frame graph as Graphviz, the views of a glTF file, opaque-only
// scenes, visible counts and the equivalence switches. On the device, with
// validation on and fatal (SKYGLASS_VALIDATION=1, as CTest sets it).
#include "skyglass/engine.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

namespace {

using namespace skyglass;

const std::filesystem::path k_assets = SKYGLASS_ASSET_DIR;
const std::filesystem::path k_example = k_assets / "scenes/example.json";  // has a BLEND truck
const std::filesystem::path k_box = k_assets / "gltf/Box/glTF-Binary/Box.glb";

EngineOptions plain_options(uint32_t width = 64, uint32_t height = 36) {
  EngineOptions o = EngineOptions::from_environment();
  o.width = width;
  o.height = height;
  o.atmosphere.enabled = false;
  return o;
}

FrameRequest corner_view() {
  FrameRequest r;
  r.pose = CameraPose::look_at({14, 4, 18}, {0, 1, 3});
  r.vertical_fov_rad = 0.87;
  return r;
}

template <typename F>
Error error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no skyglass::Error thrown";
  return Error(ErrorCode::Internal, "none");
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ApiEngineOptions, SetOptionsChangesTheFramesAndKeepsThemDeterministic) {
  Engine engine(plain_options());
  engine.load_scene(k_example);
  const Frame linked = engine.render(corner_view());
  ASSERT_TRUE(linked.stats.has_transparency);
  EXPECT_EQ(linked.stats.transparency, "linked-list");

  EngineOptions o = plain_options(32, 18);
  o.transparency = Transparency::Wboit;
  engine.set_options(o);
  const Frame wboit = engine.render(corner_view());
  EXPECT_EQ(wboit.width, 32u);
  EXPECT_EQ(wboit.height, 18u);
  EXPECT_EQ(wboit.rgba32f.size(), size_t(32) * 18 * 4);
  EXPECT_EQ(wboit.stats.transparency, "wboit");
  // Each technique words its own figures: the list its fragments and pool, WBOIT none.
  EXPECT_TRUE(contains(linked.stats.transparency_summary,
                       std::to_string(linked.stats.transparent_fragments) + " fragments"))
      << linked.stats.transparency_summary;
  EXPECT_TRUE(contains(linked.stats.transparency_summary, "pool")) << linked.stats.transparency_summary;
  EXPECT_TRUE(wboit.stats.transparency_summary.empty()) << wboit.stats.transparency_summary;

  // Back to the first options: the same frame, bit for bit.
  engine.set_options(plain_options());
  EXPECT_EQ(engine.render(corner_view()).rgba32f, linked.rgba32f);
}

TEST(ApiEngineOptions, ADistortedCameraFollowsAResize) {
  Engine engine(plain_options());
  engine.load_scene(k_box);
  FrameRequest r;
  r.pose = CameraPose::look_at({2, 1.5, 3}, {0, 0, 0});
  r.intrinsics = Intrinsics{40.0, 40.0, 31.5, 17.5};
  r.distortion = Distortion{LensModel::BrownConrady, -0.2, 0.05};
  r.outputs.distance = true;
  const Frame wide = engine.render(r);
  EXPECT_EQ(wide.distance_m.size(), size_t(64) * 36);
  // The same lens: the warp made for 64x36 must not serve the 32x18 output.
  engine.set_options(plain_options(32, 18));
  const Frame small = engine.render(r);
  EXPECT_EQ(small.width, 32u);
  ASSERT_EQ(small.distance_m.size(), size_t(32) * 18);
  size_t box = 0;
  for (const float d : small.distance_m) box += std::isfinite(d) ? 1 : 0;
  EXPECT_GT(box, 0u);
}

TEST(ApiEngineOptions, SetOptionsRefusesDeviceChangesAndBadValuesAndChangesNothing) {
  Engine engine(plain_options());
  engine.load_scene(k_box);
  EngineOptions o = plain_options();
  o.device = "another GPU";
  const Error device = error_of([&] { engine.set_options(o); });
  EXPECT_EQ(device.code(), ErrorCode::InvalidOptions);
  EXPECT_TRUE(contains(device.what(), "EngineOptions.device")) << device.what();

  o = plain_options(16, 16);
  o.transparency_knobs["list-depth"] = 7;
  const Error depth = error_of([&] { engine.set_options(o); });
  EXPECT_EQ(depth.code(), ErrorCode::InvalidOptions);
  EXPECT_TRUE(contains(depth.what(), "list-depth must be 8, 16 or 32, not 7")) << depth.what();
  EXPECT_EQ(engine.options().width, 64u);  // the refused options left the old ones
  EXPECT_EQ(engine.render(FrameRequest{}).width, 64u);

  o = plain_options();
  o.atmosphere.luts.orders = 2;
  o.atmosphere.luts.adaptive_epsilon = 0.01;
  EXPECT_EQ(error_of([&] { engine.set_options(o); }).code(), ErrorCode::InvalidOptions);
  o = plain_options();
  o.atmosphere.luts.scattering_size = std::array<uint32_t, 4>{1, 1, 1, 1};
  const Error size = error_of([&] { Engine bad(o); });
  EXPECT_EQ(size.code(), ErrorCode::InvalidOptions);
  EXPECT_TRUE(contains(size.what(), "scattering")) << size.what();
}

TEST(ApiEngineOptions, GraphDotShowsTheConfiguredTechniquesPasses) {
  Engine engine(plain_options());
  engine.load_scene(k_example);
  const std::string linked = engine.graph_dot(corner_view());
  EXPECT_TRUE(contains(linked, "digraph")) << linked.substr(0, 200);
  EXPECT_TRUE(contains(linked, "gbuffer"));
  EXPECT_TRUE(contains(linked, "list.insert"));
  EngineOptions o = plain_options();
  o.transparency = Transparency::Forward;
  engine.set_options(o);
  const std::string forward = engine.graph_dot(corner_view());
  EXPECT_TRUE(contains(forward, "transparency.forward"));
  EXPECT_FALSE(contains(forward, "list.insert"));
  // Without BLEND draws there is no transparency pass at all.
  engine.load_scene(k_example, LoadOptions{.opaque_only = true});
  const std::string opaque = engine.graph_dot(corner_view());
  EXPECT_TRUE(contains(opaque, "gbuffer"));
  EXPECT_FALSE(contains(opaque, "transparency."));
}

TEST(ApiEngineOptions, AGltfWithoutCamerasHasAnOverviewThatFramesIt) {
  Engine engine(plain_options());
  engine.load_scene(k_box);
  const std::vector<SceneView> views = engine.views();
  ASSERT_EQ(views.size(), 1u);
  EXPECT_EQ(views[0].name, "overview");
  EXPECT_EQ(views[0].source, SceneView::Source::Framing);
  FrameRequest r;
  r.pose = views[0].pose;
  r.vertical_fov_rad = views[0].vertical_fov_rad;
  r.outputs.distance = true;
  const Frame f = engine.render(r);
  size_t box = 0;
  for (const float d : f.distance_m) box += std::isfinite(d) ? 1 : 0;
  EXPECT_GT(box, f.distance_m.size() / 10);  // the framed box fills a good part of the image
  EXPECT_LT(box, f.distance_m.size());       // and background shows around it
}

TEST(ApiEngineOptions, OpaqueOnlyLeavesOutTheTransparentDraws) {
  Engine engine(plain_options());
  engine.load_scene(k_example);
  const VisibleCounts all = engine.visible_counts(corner_view());
  EXPECT_GT(all.blend_draws, 0u);
  EXPECT_GT(all.draws, all.blend_draws);
  EXPECT_LE(all.draws, all.draws_total);
  EXPECT_TRUE(engine.render(corner_view()).stats.has_transparency);

  engine.load_scene(k_example, LoadOptions{.opaque_only = true});
  const VisibleCounts opaque = engine.visible_counts(corner_view());
  EXPECT_EQ(opaque.blend_draws, 0u);
  EXPECT_EQ(opaque.draws, all.draws - all.blend_draws);
  EXPECT_EQ(opaque.objects_total, all.objects_total);  // objects keep their opaque draws
  const Frame f = engine.render(corner_view());
  EXPECT_FALSE(f.stats.has_transparency);
  EXPECT_EQ(f.stats.opaque_draws, opaque.draws_total);
}

TEST(ApiEngineOptions, EquivalenceChecksOffGiveTheSameImage) {
  Engine engine(plain_options());
  engine.load_scene(k_example);
  FrameRequest r = corner_view();
  r.pose = CameraPose::look_at({0, 2, 20}, {0, 2, 40});  // away from most of the scene
  const Frame culled = engine.render(r);
  EngineOptions o = plain_options();
  o.checks.frustum_culling = false;
  o.checks.gbuffer_material_variants = false;
  engine.set_options(o);
  const Frame all = engine.render(r);
  EXPECT_EQ(all.stats.opaque_draws_drawn, all.stats.opaque_draws);
  EXPECT_LT(culled.stats.opaque_draws_drawn, culled.stats.opaque_draws);  // the switch reached the renderer
  EXPECT_EQ(all.rgba32f, culled.rgba32f);
}

}  // namespace
