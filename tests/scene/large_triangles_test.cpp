// Splitting of kilometre-sized triangles before upload (engine/scene/large_triangles.hpp):
// every resulting edge within the bound in world units, the surface, winding and
// attributes unchanged, small triangles and other primitives left alone.
#include "engine/scene/large_triangles.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <optional>

namespace skyglass::scene {
namespace {

/// A square of side `size` at y = 0 (two triangles) plus a 1 m triangle, drawn by one draw each.
Scene two_primitives(float size, glm::mat4 world = glm::mat4(1.0f)) {
  Scene s;
  s.source = "synthetic";
  s.materials.push_back({});
  const auto add = [&](std::vector<glm::vec3> corners, std::vector<uint32_t> idx) {
    Primitive p;
    p.first_index = uint32_t(s.indices.size());
    p.index_count = uint32_t(idx.size());
    p.vertex_offset = int32_t(s.vertices.size());
    p.vertex_count = uint32_t(corners.size());
    for (const glm::vec3& c : corners) {
      Vertex v;
      v.position = c;
      v.normal = {0, 1, 0};
      v.uv = {c.x, c.z};
      v.color = {c.x / size, 1, 1, 1};
      s.vertices.push_back(v);
      p.bounds.extend(c);
    }
    s.indices.insert(s.indices.end(), idx.begin(), idx.end());
    Draw d;
    d.primitive = uint32_t(s.primitives.size());
    d.world = world;
    s.primitives.push_back(p);
    s.draws.push_back(d);
  };
  add({{0, 0, 0}, {size, 0, 0}, {size, 0, -size}, {0, 0, -size}}, {0, 1, 2, 0, 2, 3});
  add({{0, 1, 0}, {1, 1, 0}, {0, 1, -1}}, {0, 1, 2});
  return s;
}

/// The scene with its geometry replaced by the split one.
Scene apply(Scene s, const SplitGeometry& g) {
  s.vertices = g.vertices;
  s.indices = g.indices;
  s.primitives = g.primitives;
  return s;
}

struct Stats {
  double area = 0.0, longest = 0.0;
  size_t triangles = 0;
  bool all_face_up = true;
};

Stats stats(const Scene& s, uint32_t primitive, float scale = 1.0f) {
  Stats r;
  const Primitive& p = s.primitives[primitive];
  for (uint32_t t = 0; t < p.index_count; t += 3) {
    const Vertex* v = &s.vertices[size_t(p.vertex_offset)];
    const uint32_t* i = &s.indices[p.first_index + t];
    const glm::dvec3 a(v[i[0]].position), b(v[i[1]].position), c(v[i[2]].position);
    const glm::dvec3 n = glm::cross(b - a, c - a);
    r.area += 0.5 * glm::length(n) * scale * scale;
    r.all_face_up = r.all_face_up && n.y > 0.0;
    r.longest =
        std::max({r.longest, glm::length(b - a) * scale, glm::length(c - b) * scale, glm::length(a - c) * scale});
    ++r.triangles;
    // Every vertex keeps the attributes of the plane it lies on.
    for (int k = 0; k < 3; ++k) {
      const Vertex& x = v[i[k]];
      EXPECT_NEAR(x.uv.x, x.position.x, 1e-3f);
      EXPECT_NEAR(x.uv.y, x.position.z, 1e-3f);
    }
  }
  return r;
}

TEST(LargeTriangles, SquareOfFortyKilometresIsSplitIntoEdgesBelowTheBound) {
  const Scene before = two_primitives(40000.0f);
  ASSERT_TRUE(has_large_triangles(before));
  const std::optional<SplitGeometry> g = split_large_triangles(before, 400.0f);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->triangles_split, 2u);
  const Scene s = apply(before, *g);
  const Stats big = stats(s, 0), small = stats(s, 1);
  EXPECT_LE(big.longest, 400.0);
  EXPECT_EQ(big.triangles, 2u * 256u * 256u);  // diagonal 56.6 km / 400 m -> 256 per side
  EXPECT_NEAR(big.area, 40000.0 * 40000.0, 1e-4 * 40000.0 * 40000.0);
  EXPECT_TRUE(big.all_face_up) << "winding must be kept";
  EXPECT_EQ(small.triangles, 1u);
  EXPECT_FALSE(has_large_triangles(s));
}

TEST(LargeTriangles, TheBoundIsInWorldUnitsThroughTheDrawTransform) {
  // 100 m in object units, drawn 10x larger: 1 km in the world.
  const Scene before = two_primitives(100.0f, glm::scale(glm::mat4(1.0f), glm::vec3(10.0f)));
  ASSERT_TRUE(has_large_triangles(before, 400.0f));
  const std::optional<SplitGeometry> g = split_large_triangles(before, 400.0f);
  ASSERT_TRUE(g);
  const Scene s = apply(before, *g);
  EXPECT_LE(stats(s, 0, 10.0f).longest, 400.0);
  EXPECT_EQ(stats(s, 1).triangles, 1u);
}

TEST(LargeTriangles, SmallScenesAreLeftAsTheyAre) {
  const Scene s = two_primitives(300.0f);
  EXPECT_FALSE(has_large_triangles(s, 500.0f));
  EXPECT_FALSE(split_large_triangles(s, 500.0f)) << "nothing to split: the scene's own arrays serve";
  EXPECT_THROW(split_large_triangles(s, 0.0f), std::invalid_argument);
}

}  // namespace
}  // namespace skyglass::scene
