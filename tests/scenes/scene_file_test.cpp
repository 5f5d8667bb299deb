// Scene files: composition of several glTFs, prefabs, instance sets and
// material overrides, and every kind of malformed file refused with a
// message that names the JSON path.
#include "engine/scene/scene_file.hpp"
#include "engine/scene/visibility.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <unistd.h>

namespace {

using namespace skyglass::scene;
using nlohmann::json;

const std::filesystem::path k_assets = std::filesystem::path(SKYGLASS_ASSET_DIR) / "gltf";

class SceneFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("skyglass_scene_file_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
            "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // A valid file: a box, a textured box in a prefab, 10 random boxes, one view.
  json valid() const {
    return {{"skyglass_scene", 1},
            {"models", {{"box", (k_assets / "Box/glTF-Binary/Box.glb").string()},
                        {"tbox", (k_assets / "BoxTextured/glTF-Binary/BoxTextured.glb").string()}}},
            {"materials", {{"glass", {{"base_color", {0, 0, 1, 0.3}}, {"alpha_mode", "BLEND"}}}}},
            {"prefabs", {{"pair", {{{"model", "box"}}, {{"model", "tbox"}, {"transform", {{"translation", {2, 0, 0}}}}}}}}},
            {"instances", {{{"name", "a"}, {"model", "box"}, {"transform", {{"translation", {0, 0, -5}}, {"scale", 2}}}},
                           {{"prefab", "pair"}, {"material", "glass"}}}},
            {"instance_sets", {{{"model", "box"}, {"count", 10}, {"seed", 3},
                                {"region", {{"min", {-10, 0, -10}}, {"max", {10, 0, 10}}}}}}},
            {"views", {{{"name", "front"}, {"position", {0, 1, 10}}, {"look_at", {0, 0, 0}}, {"yfov_deg", 50}}}},
            {"sun", {{"date", "2024-06-21"}, {"time", "12:00"}, {"latitude_deg", 48}, {"longitude_deg", 11}}},
            {"atmosphere", {{"mie_scale", 2}}},
            {"visibility_m", 20000},
            {"exposure", 12}};
  }
  std::filesystem::path write(const json& doc) const {
    const auto p = dir_ / "scene.json";
    std::ofstream(p) << doc.dump();
    return p;
  }
  // Expects a SceneError containing every needle.
  void expect_error(const json& doc, const std::vector<std::string>& needles) const {
    try {
      (void)load_scene_file(write(doc));
      ADD_FAILURE() << "accepted: " << doc.dump();
    } catch (const SceneError& e) {
      for (const auto& n : needles) EXPECT_NE(std::string(e.what()).find(n), std::string::npos) << "'" << n << "' not in: " << e.what();
    }
  }
  std::filesystem::path dir_;
};

TEST_F(SceneFileTest, ComposesModelsPrefabsSetsAndOverrides) {
  const SceneFile f = load_scene_file(write(valid()));
  // 1 box + prefab (box + textured box) + 10 boxes.
  ASSERT_EQ(f.objects.size(), 13u);
  EXPECT_EQ(f.objects[0].name, "a");
  EXPECT_EQ(f.scene.draws.size(), 13u);
  // Each glTF is loaded once: Box and BoxTextured have one primitive each,
  // plus one overridden copy for each primitive drawn with "glass".
  EXPECT_EQ(f.scene.primitives.size(), 4u);
  EXPECT_EQ(f.scene.images.size(), 1u);
  const Draw& glass = f.scene.draws[f.objects[2].first_draw];
  EXPECT_EQ(f.scene.materials[f.scene.primitives[glass.primitive].material].alpha_mode, AlphaMode::Blend);
  EXPECT_TRUE(f.scene.materials[f.scene.primitives[glass.primitive].material].base_color_texture.valid());
  EXPECT_TRUE(f.scene.has_blend_materials());
  // Scale 2 then translate: the box spans z in [-6, -4].
  const Aabb b = f.scene.primitives[f.scene.draws[0].primitive].bounds.transformed(f.scene.draws[0].world);
  EXPECT_NEAR(b.min.z, -6.0f, 1e-5f);
  EXPECT_NEAR(b.max.z, -4.0f, 1e-5f);
  ASSERT_EQ(f.views.size(), 1u);
  EXPECT_NEAR(f.view("front").camera.yfov, 50.0f * 3.14159265f / 180.0f, 1e-5f);
  EXPECT_TRUE(f.sun.has_date_time());
  EXPECT_EQ(f.atmosphere.at("mie_scale"), 2.0);
  EXPECT_EQ(*f.visibility_m, 20000.0);
  EXPECT_EQ(*f.exposure_ev100, 12.0);
  // The same seed gives the same set; another seed another one.
  const SceneFile again = load_scene_file(write(valid()));
  EXPECT_EQ(again.scene.draws.back().world, f.scene.draws.back().world);
  json other = valid();
  other["instance_sets"][0]["seed"] = 4;
  EXPECT_NE(load_scene_file(write(other)).scene.draws.back().world, f.scene.draws.back().world);
  // The view sees the boxes.
  const ViewCounts c = count_visible(f.scene, f.objects, camera_view(f.views[0].camera, 16.0f / 9.0f));
  EXPECT_GT(c.objects, 0u);
  EXPECT_EQ(c.triangles, c.draws * 12);
  EXPECT_THROW((void)f.view("nope"), SceneError);
}

TEST_F(SceneFileTest, WrongTypesNameTheJsonPath) {
  json d = valid();
  d["instances"][0]["transform"]["scale"] = {1, 2};
  expect_error(d, {"scene.json", "$.instances[0].transform.scale", "expected a number or an array of 3 numbers"});
  d = valid();
  d["instances"][1]["transform"] = {{"translation", {1, "x", 3}}};
  expect_error(d, {"$.instances[1].transform.translation: expected an array of 3 numbers"});
  d = valid();
  d["views"][0]["yfov_deg"] = "wide";
  expect_error(d, {"$.views[0].yfov_deg: expected a number, got a string"});
  d = valid();
  d["instance_sets"][0]["count"] = -1;
  expect_error(d, {"$.instance_sets[0].count: expected a non-negative integer"});
  d = valid();
  d["instances"][0]["modle"] = "box";
  expect_error(d, {"$.instances[0].modle: unknown member"});
  d = valid();
  d["sun"] = {{"date", "21.06.2024"}, {"time", "12:00"}, {"latitude_deg", 48}, {"longitude_deg", 11}};
  expect_error(d, {"$.sun.date: expected a date \"YYYY-MM-DD\""});
  d = valid();
  d["skyglass_scene"] = 2;
  expect_error(d, {"$.skyglass_scene: unsupported scene file version"});
  d = valid();
  d["materials"]["glass"]["alpha_mode"] = "CLEAR";
  expect_error(d, {"$.materials.glass.alpha_mode: expected \"OPAQUE\", \"MASK\" or \"BLEND\""});
  std::ofstream(dir_ / "bad.json") << "{ \"skyglass_scene\": 1,";
  EXPECT_THROW((void)load_scene_file(dir_ / "bad.json"), SceneError);
}

TEST_F(SceneFileTest, UnknownNamesAndMissingFiles) {
  json d = valid();
  d["instances"][0]["model"] = "house";
  expect_error(d, {"$.instances[0].model: no model named 'house'"});
  d = valid();
  d["instances"][1]["prefab"] = "nope";
  expect_error(d, {"$.instances[1].prefab: no prefab named 'nope'"});
  d = valid();
  d["instances"][0]["material"] = "steel";
  expect_error(d, {"$.instances[0].material: no material named 'steel'"});
  d = valid();
  d["models"]["box"] = "missing/box.glb";
  expect_error(d, {"$.models.box", "not found", "missing/box.glb"});
  d = valid();
  d["views"].push_back(d["views"][0]);
  expect_error(d, {"$.views[1].name: a view named 'front' already exists"});
  expect_error(d, {});
  EXPECT_THROW((void)load_scene_file(dir_ / "absent.json"), SceneError);
}

TEST_F(SceneFileTest, CyclicPrefabsAndHugeCountsAreRefused) {
  json d = valid();
  d["prefabs"]["a"] = {{{"prefab", "b"}}};
  d["prefabs"]["b"] = {{{"model", "box"}}, {{"prefab", "a"}}};
  d["instances"] = {{{"prefab", "a"}}};
  expect_error(d, {"$.prefabs.b[1].prefab: prefab 'a' contains itself (a -> b -> a)"});
  d = valid();
  d["instance_sets"][0]["count"] = 100000000;
  expect_error(d, {"$.instance_sets[0].count: 100000000 is too large; at most 100000"});
  // Nested prefabs that multiply: 10 levels of x10 = 10^10 objects.
  d = valid();
  // Appended, not "p" + std::to_string(level): GCC 12 at -O3 reports a false
  // -Wrestrict in that inlined operator+.
  const auto prefab = [](int level) {
    std::string name = "p";
    name += std::to_string(level);
    return name;
  };
  for (int i = 0; i < 10; ++i) {
    json parts = json::array();
    for (int k = 0; k < 10; ++k) parts.push_back(i == 0 ? json{{"model", "box"}} : json{{"prefab", prefab(i - 1)}});
    d["prefabs"][prefab(i)] = parts;
  }
  d["instances"] = {{{"prefab", "p9"}}};
  expect_error(d, {"expands to more than 1000000 objects"});
}

TEST(SceneFileExample, RepositoryExampleLoads) {
  const SceneFile f = load_scene_file(std::filesystem::path(SKYGLASS_ASSET_DIR) / "scenes/example.json");
  EXPECT_EQ(f.objects.size(), 16u);  // 2 trucks + 1 block (2) + 6 blocks (12)
  EXPECT_EQ(f.views.size(), 2u);
  EXPECT_TRUE(f.exposure_auto);
  EXPECT_TRUE(f.scene.has_blend_materials());
  EXPECT_TRUE(f.scene.warnings.empty()) << f.scene.warnings.front();
}

}  // namespace
