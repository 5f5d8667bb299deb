// without_blend_draws(): the opaque part of a scene file, with every object's
// draw range remapped onto the draws that remain.
#include "engine/scene/visibility.hpp"

#include <gtest/gtest.h>

namespace {

using namespace skyglass::scene;

// Primitive 0 is opaque, primitive 1 is BLEND; draws follow `pattern`
// ('o' opaque, 'b' blend).
SceneFile file_of(const std::string& pattern, const std::vector<SceneObject>& objects) {
  SceneFile f;
  f.scene.materials.resize(2);
  f.scene.materials[1].alpha_mode = AlphaMode::Blend;
  f.scene.primitives.resize(2);
  f.scene.primitives[1].material = 1;
  for (const char c : pattern) f.scene.draws.push_back(Draw{c == 'b' ? 1u : 0u});
  f.objects = objects;
  return f;
}

TEST(BlendDraws, ObjectsKeepTheirOpaqueDrawsInOrder) {
  // Objects: [o b o] [b b] [o] [b o].
  const SceneFile f = file_of("obobbobo", {{"a", 0, 3}, {"b", 3, 2}, {"c", 5, 1}, {"d", 6, 2}});
  ASSERT_TRUE(f.scene.is_blend(f.scene.draws[1]));
  ASSERT_FALSE(f.scene.is_blend(f.scene.draws[0]));
  const SceneFile o = without_blend_draws(f);
  ASSERT_EQ(o.scene.draws.size(), 4u);
  for (const Draw& d : o.scene.draws) EXPECT_FALSE(o.scene.is_blend(d));
  ASSERT_EQ(o.objects.size(), 4u);
  EXPECT_EQ(o.objects[0].first_draw, 0u);
  EXPECT_EQ(o.objects[0].draw_count, 2u);
  EXPECT_EQ(o.objects[1].draw_count, 0u);  // only BLEND draws: kept, empty
  EXPECT_EQ(o.objects[2].first_draw, 2u);
  EXPECT_EQ(o.objects[2].draw_count, 1u);
  EXPECT_EQ(o.objects[3].first_draw, 3u);
  EXPECT_EQ(o.objects[3].draw_count, 1u);
}

TEST(BlendDraws, ARangePastTheDrawsIsClampedNotRead) {
  const SceneFile o = without_blend_draws(file_of("ob", {{"a", 1, 5}, {"b", 9, 3}}));
  ASSERT_EQ(o.scene.draws.size(), 1u);
  EXPECT_EQ(o.objects[0].draw_count, 0u);
  EXPECT_EQ(o.objects[1].draw_count, 0u);
}

}  // namespace
