// OrientationTest (README): "if each coloured arrow points directly at a
// target of the same colour, the test passes". Each arrow is rendered alone
// and then its target alone, from outside the face the arrow sits on; in the
// image the line through the arrow's pixels (its principal axis) must pass
// through the target's pixels. A control transposes the arrows' rotations,
// the failure the README shows.
#include "model_render.hpp"
#include "tests/support/vulkan_test.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace skyglass {
namespace {

struct Blob {
  glm::dvec2 centroid{0};
  glm::dvec2 axis{0};  ///< unit principal axis
  size_t pixels = 0;
};

Blob blob_of(const test::ModelShot& shot) {
  Blob b;
  glm::dvec2 sum(0);
  std::vector<glm::dvec2> points;
  for (uint32_t y = 0; y < shot.height; ++y)
    for (uint32_t x = 0; x < shot.width; ++x)
      if (std::isfinite(shot.frame.distance[size_t(y) * shot.width + x])) points.emplace_back(x + 0.5, y + 0.5);
  b.pixels = points.size();
  if (points.empty()) return b;
  for (const auto& p : points) sum += p;
  b.centroid = sum / double(points.size());
  double xx = 0, xy = 0, yy = 0;
  for (const auto& p : points) {
    const glm::dvec2 d = p - b.centroid;
    xx += d.x * d.x;
    xy += d.x * d.y;
    yy += d.y * d.y;
  }
  const double angle = 0.5 * std::atan2(2.0 * xy, xx - yy);
  b.axis = glm::dvec2(std::cos(angle), std::sin(angle));
  return b;
}

// Only the draws of meshes whose name contains `needle`.
scene::Scene only(const scene::Scene& s, const std::string& needle) {
  scene::Scene out = s;
  out.draws.clear();
  std::vector<bool> keep(s.primitives.size(), false);
  for (const scene::Mesh& m : s.meshes)
    if (m.name.find(needle) != std::string::npos)
      for (uint32_t p : m.primitives) keep[p] = true;
  for (const scene::Draw& d : s.draws)
    if (keep[d.primitive]) out.draws.push_back(d);
  return out;
}

// Perpendicular distance (pixels) of the target's centroid from the arrow's axis line.
double miss_distance(core::Context& ctx, const scene::Scene& s, const std::string& id) {
  const scene::Scene arrow = only(s, "ArrowMesh" + id), target = only(s, "TargetMesh" + id);
  EXPECT_FALSE(arrow.draws.empty()) << id;
  EXPECT_FALSE(target.draws.empty()) << id;
  if (arrow.draws.empty() || target.draws.empty()) return 1e9;
  // Look at the cube face the arrow sits on (its node translation is +-5 on one axis).
  const glm::vec3 at(arrow.draws[0].world[3]);
  const int axis = std::abs(at.x) > 1 ? 0 : std::abs(at.y) > 1 ? 1 : 2;
  test::ShotOptions o;
  o.from = glm::vec3(0);
  o.from[axis] = at[axis] > 0 ? 1.0f : -1.0f;
  o.up = axis == 1 ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
  o.sun = o.from;
  // Same framing for both shots: frame the whole model.
  scene::Scene a = arrow, t = target;
  a.bounds = t.bounds = s.bounds;
  const Blob ba = blob_of(test::shoot(ctx, a, o)), bt = blob_of(test::shoot(ctx, t, o));
  EXPECT_GT(ba.pixels, 50u) << id;
  EXPECT_GT(bt.pixels, 5u) << id;
  const glm::dvec2 d = bt.centroid - ba.centroid;
  return std::abs(d.x * ba.axis.y - d.y * ba.axis.x);
}

class GltfOrientation : public test::VulkanTest {};

TEST_F(GltfOrientation, EveryArrowPointsAtItsTarget) {
  const auto path = test::shared_model("OrientationTest/glTF-Binary/OrientationTest.glb");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  const scene::Scene s = scene::load_gltf(path);
  for (const char* id : {"X1", "X2", "Y1", "Y2", "Z1", "Z2"}) {
    SCOPED_TRACE(id);
    EXPECT_LT(miss_distance(ctx(), s, id), 2.0);
  }
  // Control: transposed rotations (the README's failure) miss by several pixels.
  scene::Scene broken = s;
  for (scene::Draw& d : broken.draws) {
    const glm::vec4 t = d.world[3];
    d.world = glm::mat4(glm::transpose(glm::mat3(d.world)));
    d.world[3] = t;
  }
  int misses = 0;
  for (const char* id : {"X1", "X2", "Y1", "Y2", "Z1", "Z2"}) misses += miss_distance(ctx(), broken, id) > 4.0;
  EXPECT_GE(misses, 5);
}

}  // namespace
}  // namespace skyglass
