// Renders the Box and BoxTextured models on lavapipe and checks the image
// against analytic ray casts of the box: coverage, Z distance, lighting, texture.
#include "engine/renderer/renderer.hpp"
#include "engine/scene/scene.hpp"
#include "engine/scene/view.hpp"
#include "ray_box.hpp"
#include "tests/support/vulkan_test.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <numeric>

namespace skyglass {
namespace {

constexpr uint32_t k_width = 240;
constexpr uint32_t k_height = 180;

struct Rendered {
  scene::Scene scene;
  scene::ViewSetup view;
  renderer::Frame frame;
};

// A camera on the +X +Y +Z side looking at the box centre, with the sun mostly
// from +X so the +X face is lit and the +Z face only grazed.
Rendered render_box(core::Context& ctx, const std::string& file) {
  Rendered r;
  r.scene = scene::load_gltf(std::string(SKYGLASS_ASSET_DIR) + "/gltf/" + file);
  scene::Camera cam;
  const glm::vec3 eye(1.6f, 1.2f, 2.0f);
  cam.world = glm::inverse(glm::lookAt(eye, r.scene.bounds.center(), glm::vec3(0, 1, 0)));
  cam.yfov = 0.7f;
  cam.znear = 0.05f;
  cam.zfar = 100.0f;
  r.view = scene::camera_view(cam, float(k_width) / float(k_height));
  renderer::Renderer renderer(ctx);
  renderer.load_scene(r.scene);
  renderer::FrameSettings settings;
  settings.width = k_width;
  settings.height = k_height;
  settings.sun_direction = glm::normalize(glm::vec3(1.0f, 0.25f, 0.05f));
  r.frame = renderer.render(r.view, settings);
  return r;
}

struct FaceStats {
  double sum = 0, sum_sq = 0;
  size_t count = 0;
  double mean() const { return count ? sum / double(count) : 0.0; }
  double stddev() const { return count ? std::sqrt(std::max(0.0, sum_sq / double(count) - mean() * mean())) : 0.0; }
};

struct Comparison {
  size_t coverage_mismatch = 0;
  size_t hits = 0;
  size_t distance_errors = 0;  ///< hit pixels whose Z is off by more than 1 %
  double max_relative_distance_error = 0;
  FaceStats plus_x, plus_z;  ///< radiance luminance per face (interior pixels)
  FaceStats plus_x_ldr;      ///< tonemapped luminance of the +X face
};

Comparison compare_with_ray_cast(const Rendered& r) {
  const glm::mat4 inv = glm::inverse(r.view.projection * r.view.view);
  Comparison c;
  for (uint32_t y = 0; y < k_height; ++y)
    for (uint32_t x = 0; x < k_width; ++x) {
      const size_t i = size_t(y) * k_width + x;
      const glm::vec3 dir = test::pixel_ray(inv, r.view.position, x, y, k_width, k_height);
      const auto hit = test::intersect_box(r.view.position, dir, r.scene.bounds);
      const float z = r.frame.distance[i];
      const bool rendered_hit = std::isfinite(z);
      if (rendered_hit != hit.has_value()) {
        ++c.coverage_mismatch;
        continue;
      }
      if (!hit) continue;
      ++c.hits;
      const double rel = std::abs(double(z) - hit->distance) / hit->distance;
      c.max_relative_distance_error = std::max(c.max_relative_distance_error, rel);
      if (rel > 0.01) ++c.distance_errors;
      const float* p = &r.frame.radiance[i * 4];
      const double lum = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      const uint8_t* q = &r.frame.ldr[i * 4];
      const double ldr_lum = 0.2126 * q[0] + 0.7152 * q[1] + 0.0722 * q[2];
      FaceStats* face = hit->normal.x > 0.5f ? &c.plus_x : hit->normal.z > 0.5f ? &c.plus_z : nullptr;
      if (face) {
        face->sum += lum;
        face->sum_sq += lum * lum;
        ++face->count;
      }
      if (hit->normal.x > 0.5f) {
        c.plus_x_ldr.sum += ldr_lum;
        c.plus_x_ldr.sum_sq += ldr_lum * ldr_lum;
        ++c.plus_x_ldr.count;
      }
    }
  return c;
}

class BoxRenderTest : public test::VulkanTest {};

TEST_F(BoxRenderTest, BoxCoversTheRayCastPixelsWithExactDistance) {
  const Rendered r = render_box(ctx(), "Box/glTF-Binary/Box.glb");
  ASSERT_EQ(r.frame.distance.size(), size_t(k_width) * k_height);
  const Comparison c = compare_with_ray_cast(r);
  // The box fills a good part of the frame but not all of it.
  EXPECT_GT(c.hits, size_t(k_width) * k_height / 10);
  EXPECT_LT(c.hits, size_t(k_width) * k_height * 9 / 10);
  // Only pixels whose centre lies within rasterization precision of an edge may differ.
  EXPECT_LT(double(c.coverage_mismatch), 0.01 * double(c.hits)) << c.coverage_mismatch << " mismatched pixels";
  EXPECT_EQ(c.distance_errors, 0u) << "max relative Z error " << c.max_relative_distance_error;
}

TEST_F(BoxRenderTest, SunLitFaceIsBrighterThanGrazedFace) {
  const Rendered r = render_box(ctx(), "Box/glTF-Binary/Box.glb");
  const Comparison c = compare_with_ray_cast(r);
  ASSERT_GT(c.plus_x.count, 100u);
  ASSERT_GT(c.plus_z.count, 100u);
  EXPECT_GT(c.plus_x.mean(), 2.0 * c.plus_z.mean());
  // Untextured: a flat face under a directional sun is nearly uniform.
  EXPECT_LT(c.plus_x_ldr.stddev(), 2.0);
  for (float v : r.frame.radiance) ASSERT_TRUE(std::isfinite(v) && v >= 0.0f);
}

TEST_F(BoxRenderTest, TextureShowsOnBoxTextured) {
  const Rendered plain = render_box(ctx(), "Box/glTF-Binary/Box.glb");
  const Rendered textured = render_box(ctx(), "BoxTextured/glTF-Binary/BoxTextured.glb");
  const Comparison c = compare_with_ray_cast(textured);
  EXPECT_LT(double(c.coverage_mismatch), 0.01 * double(c.hits));
  ASSERT_GT(c.plus_x_ldr.count, 100u);
  // The Cesium logo texture makes the face vary strongly; the plain box does not.
  const double plain_sd = compare_with_ray_cast(plain).plus_x_ldr.stddev();
  EXPECT_GT(c.plus_x_ldr.stddev(), 10.0);
  EXPECT_GT(c.plus_x_ldr.stddev(), 5.0 * plain_sd + 5.0);
}

TEST_F(BoxRenderTest, SecondFrameIsBitIdentical) {
  const Rendered a = render_box(ctx(), "BoxTextured/glTF-Binary/BoxTextured.glb");
  const Rendered b = render_box(ctx(), "BoxTextured/glTF-Binary/BoxTextured.glb");
  EXPECT_EQ(a.frame.ldr, b.frame.ldr);
  EXPECT_EQ(0, std::memcmp(a.frame.radiance.data(), b.frame.radiance.data(), a.frame.radiance.size() * sizeof(float)));
}

}  // namespace
}  // namespace skyglass
