// The projection conventions of view.hpp, checked numerically: these are
// what the shaders rely on, so a change here must be deliberate.
#include "engine/scene/view.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace {

using namespace skyglass::scene;

glm::vec3 project(const ViewSetup& v, glm::vec3 world) {
  const glm::vec4 clip = v.projection * v.view * glm::vec4(world, 1.0f);
  return glm::vec3(clip) / clip.w;
}

Aabb box(glm::vec3 lo, glm::vec3 hi) {
  Aabb b;
  b.extend(lo);
  b.extend(hi);
  return b;
}

void expect_all_corners_visible(const Aabb& b, const Camera& cam, float aspect) {
  const ViewSetup v = camera_view(cam, aspect);
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 c{(i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z};
    const glm::vec3 ndc = project(v, c);
    EXPECT_GE(ndc.x, -1.0f) << "corner " << i;
    EXPECT_LE(ndc.x, 1.0f) << "corner " << i;
    EXPECT_GE(ndc.y, -1.0f) << "corner " << i;
    EXPECT_LE(ndc.y, 1.0f) << "corner " << i;
    EXPECT_GT(ndc.z, 0.0f) << "corner " << i;
    EXPECT_LT(ndc.z, 1.0f) << "corner " << i;
  }
}

TEST(View, PerspectiveMapsNearToZeroFarToOneAndFlipsY) {
  const glm::mat4 p = vulkan_perspective(0.8f, 1.5f, 0.5f, 100.0f);
  auto ndc = [&](glm::vec3 v) { const glm::vec4 c = p * glm::vec4(v, 1); return glm::vec3(c) / c.w; };
  EXPECT_NEAR(ndc({0, 0, -0.5f}).z, 0.0f, 1e-6f);
  EXPECT_NEAR(ndc({0, 0, -100.0f}).z, 1.0f, 1e-6f);
  // A point above the axis lands in the upper half: negative NDC y in Vulkan.
  EXPECT_LT(ndc({0, 1, -5}).y, 0.0f);
  EXPECT_GT(ndc({1, 0, -5}).x, 0.0f);
  // The top of the frustum is exactly at y = -1.
  EXPECT_NEAR(ndc({0, std::tan(0.4f) * 5, -5}).y, -1.0f, 1e-5f);
  EXPECT_NEAR(ndc({std::tan(0.4f) * 5 * 1.5f, 0, -5}).x, 1.0f, 1e-5f);
}

TEST(View, InfinitePerspectiveApproachesOne) {
  const glm::mat4 p = vulkan_perspective(0.8f, 1.0f, 0.1f, 0.0f);
  auto depth = [&](float d) { const glm::vec4 c = p * glm::vec4(0, 0, -d, 1); return c.z / c.w; };
  EXPECT_NEAR(depth(0.1f), 0.0f, 1e-6f);
  EXPECT_NEAR(depth(1e6f), 1.0f, 1e-6f);
  EXPECT_LT(depth(1e6f), 1.0f);
  EXPECT_LT(depth(10.0f), depth(20.0f));
}

TEST(View, OrthographicUsesHalfExtents) {
  const glm::mat4 p = vulkan_orthographic(2.0f, 1.0f, 1.0f, 11.0f);
  const glm::vec4 c = p * glm::vec4(2.0f, 1.0f, -6.0f, 1.0f);
  EXPECT_NEAR(c.x, 1.0f, 1e-6f);
  EXPECT_NEAR(c.y, -1.0f, 1e-6f);
  EXPECT_NEAR(c.z, 0.5f, 1e-6f);
  EXPECT_FLOAT_EQ(c.w, 1.0f);
}

TEST(View, CameraViewIsRigidEvenWithScaledNode) {
  Camera cam;
  cam.world = glm::translate(glm::mat4(1), glm::vec3(1, 2, 3)) * glm::scale(glm::mat4(1), glm::vec3(5));
  const ViewSetup v = camera_view(cam, 1.0f);
  EXPECT_NEAR(glm::distance(v.position, glm::vec3(1, 2, 3)), 0.0f, 1e-6f);
  // A point 4 m in front of the camera is 4 m away in view space.
  const glm::vec4 p = v.view * glm::vec4(1, 2, -1, 1);
  EXPECT_NEAR(p.z, -4.0f, 1e-5f);
}

TEST(View, OutputAspectOverridesFileAspect) {
  Camera cam;
  cam.aspect = 1.0f;
  cam.yfov = 1.0f;
  const ViewSetup v = camera_view(cam, 2.0f);
  EXPECT_NEAR(v.projection[0][0] * 2.0f, -v.projection[1][1], 1e-6f);
  EXPECT_FLOAT_EQ(v.yfov, 1.0f);
}

TEST(View, BadCameraValuesGiveFiniteMatrices) {
  Camera cam;
  cam.yfov = 0.0f;
  cam.znear = -1.0f;
  cam.zfar = -5.0f;
  const ViewSetup v = camera_view(cam, 0.0f);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(v.projection[c][r]));
  cam.orthographic = true;
  cam.ymag = 0.0f;
  const ViewSetup o = camera_view(cam, 1.0f);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(o.projection[c][r]));
}

TEST(View, FrameBoundsSeesEveryCorner) {
  const Aabb boxes[] = {box({-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}),
                        box({-1.4f, 0.0f, -2.4f}, {1.4f, 2.7f, 2.5f}),       // truck-sized
                        box({-100, -1, -100}, {100, 1, 100}),                // flat and wide
                        box({0, 0, 0}, {0.01f, 50, 0.01f}),                 // tall and thin
                        box({5, 5, 5}, {5, 5, 5})};                          // a point
  for (const Aabb& b : boxes) {
    for (float aspect : {16.0f / 9.0f, 1.0f, 0.5f}) {
      SCOPED_TRACE(testing::Message() << "aspect " << aspect << " box " << b.min.x << ".." << b.max.x);
      const Camera cam = frame_bounds(b, 0.8f, aspect);
      expect_all_corners_visible(b, cam, aspect);
      EXPECT_GT(cam.znear, 0.0f);
      EXPECT_GT(cam.zfar, cam.znear);
    }
  }
}

TEST(View, FrameBoundsLooksDownAtTheCentreFromAbove) {
  const Aabb b = box({-1, -1, -1}, {1, 1, 1});
  const Camera cam = frame_bounds(b);
  const glm::vec3 eye{cam.world[3]};
  EXPECT_GT(eye.x, 0.0f);
  EXPECT_GT(eye.y, 0.0f);
  EXPECT_GT(eye.z, 0.0f);
  const ViewSetup v = camera_view(cam, 16.0f / 9.0f);
  const glm::vec3 c = project(v, b.center());
  EXPECT_NEAR(c.x, 0.0f, 1e-5f);
  EXPECT_NEAR(c.y, 0.0f, 1e-5f);
}

TEST(View, FrameBoundsOfEmptyBoxIsFinite) {
  const Camera cam = frame_bounds(Aabb{});
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(cam.world[c][r]));
}

}  // namespace
