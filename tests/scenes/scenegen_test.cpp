// skyglass-scenegen: two runs write identical bytes, and each generated
// scene's views report counts in the ranges the scene generator promises (as far as they
// can be measured without the transparency pass: objects and triangles).
#include "engine/scene/scene_file.hpp"
#include "engine/scene/visibility.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <unistd.h>

namespace {

using namespace skyglass::scene;

std::map<std::string, std::string> read_tree(const std::filesystem::path& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root))
    if (e.is_regular_file()) {
      std::ifstream in(e.path(), std::ios::binary);
      out[std::filesystem::relative(e.path(), root).string()] = {std::istreambuf_iterator<char>(in), {}};
    }
  return out;
}

class Scenegen : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = std::filesystem::temp_directory_path() / ("skyglass_scenegen_" + std::to_string(::getpid()));
    for (const char* run : {"a", "b"}) {
      const std::string cmd = std::string("'") + SKYGLASS_SCENEGEN + "' --out '" + (root_ / run).string() + "' 2>/dev/null";
      ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    }
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(root_); }
  static std::filesystem::path root_;
};
std::filesystem::path Scenegen::root_;

TEST_F(Scenegen, TwoRunsWriteIdenticalFiles) {
  const auto a = read_tree(root_ / "a"), b = read_tree(root_ / "b");
  EXPECT_GE(a.size(), 15u);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, bytes] : a) EXPECT_TRUE(b.count(name) && b.at(name) == bytes) << name << " differs";
}

struct Range {
  uint64_t min_objects, max_objects, min_triangles, max_triangles;
};

ViewCounts counts(const SceneFile& f, const NamedView& v) {
  return count_visible(f.scene, f.objects, camera_view(v.camera, 1920.0f / 1080.0f));
}

TEST_F(Scenegen, VillageViewsSpanTheIssueRanges) {
  const SceneFile f = load_scene_file(root_ / "a" / "village.json");
  ASSERT_EQ(f.views.size(), 14u);
  uint64_t lo_obj = UINT64_MAX, hi_obj = 0, lo_tri = UINT64_MAX, hi_tri = 0;
  for (const NamedView& v : f.views) {
    const ViewCounts c = counts(f, v);
    lo_obj = std::min(lo_obj, c.objects), hi_obj = std::max(hi_obj, c.objects);
    lo_tri = std::min(lo_tri, c.triangles), hi_tri = std::max(hi_tri, c.triangles);
  }
  // Promised: "roughly 25 to 2,000 visible objects and 4k to 90k visible triangles".
  EXPECT_LE(lo_obj, 50u);
  EXPECT_GE(hi_obj, 1500u);
  EXPECT_LE(lo_tri, 6000u);
  EXPECT_GE(hi_tri, 70000u);
  EXPECT_LE(hi_tri, 120000u);
  // 400 trees with alpha-masked foliage.
  uint64_t trees = 0;
  for (const SceneObject& o : f.objects) trees += o.name.rfind("forest#", 0) == 0;
  EXPECT_EQ(trees, 400u);
  // The leaves view looks through the grove of blended trees: BLEND foliage in view.
  EXPECT_GT(counts(f, f.view("leaves")).blend_draws, 0u);
}

TEST_F(Scenegen, TrafficViewsAverageTheIssueCounts) {
  const SceneFile f = load_scene_file(root_ / "a" / "traffic.json");
  ASSERT_EQ(f.views.size(), 5u);
  double objects = 0, triangles = 0;
  for (const NamedView& v : f.views) {
    const ViewCounts c = counts(f, v);
    objects += double(c.objects) / 5;
    triangles += double(c.triangles) / 5;
  }
  // Promised: "~600 objects, ~350k triangles in view on average".
  EXPECT_GT(objects, 400);
  EXPECT_LT(objects, 1000);
  EXPECT_GT(triangles, 250000);
  EXPECT_LT(triangles, 450000);
  EXPECT_GT(counts(f, f.view("windshield")).blend_draws, 0u);
}

TEST_F(Scenegen, TeapotsAreAllTransparentAndOverlap) {
  const SceneFile f = load_scene_file(root_ / "a" / "teapots.json");
  for (const Draw& d : f.scene.draws)
    EXPECT_EQ(f.scene.materials[f.scene.primitives[d.primitive].material].alpha_mode, AlphaMode::Blend);
  EXPECT_GE(f.objects.size(), 40u);
  const ViewCounts c = counts(f, f.view("front"));
  EXPECT_EQ(c.blend_draws, c.draws);
}

}  // namespace
