// Geometry a camera must not misread: a 40 km ground quad of two triangles at
// y = 0 with a 10 m box standing on it, seen from 40 m up at 50-250 m. Every
// ground pixel's distance (the EXR's Z channel, used as ground truth) must put
// the surface at y = 0 within 1 cm per 100 m of distance, and the box must be
// visible down to its base: its lowest pixels have the box face's distance,
// not the ground's. The same holds for an 800 m quad (the control: small
// triangles were always right) and when the scene sits 3 km from the world
// origin (a georeferenced tile). docs/raster-fidelity.md says what was wrong.
#include "atmosphere_render_support.hpp"
#include "engine/renderer/renderer.hpp"
#include "outdoor_scene.hpp"
#include "ray_box.hpp"
#include "tests/support/vulkan_test.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <vector>

namespace skyglass {
namespace {

struct Errors {
  size_t ground = 0, box = 0;       // pixels checked
  double worst_ground_ratio = 0.0;  // max |y| / (1 cm per 100 m of distance)
  double worst_ground_y = 0.0;      // signed y of that pixel, metres
  size_t low_box_pixels = 0;        // pixels whose ray meets the box face below 0.6 m
  size_t low_box_hidden = 0;        // of those, pixels that show something nearer or farther
  double worst_box_ratio = 0.0;     // max |distance error| / (1 cm per 100 m)
};

struct Case {
  const char* name;
  float ground_half_m;
  glm::vec3 origin;  // where the scene's ground centre sits in world coordinates
};

class LargeGroundTest : public test::VulkanTest, public ::testing::WithParamInterface<Case> {
 protected:
  Errors measure(const Case& c) {
    renderer::Renderer r(ctx());
    scene::Scene s = test::outdoor_scene(c.ground_half_m, {});
    const glm::vec3 box_lo = c.origin + glm::vec3(-5.0f, 0.0f, -70.0f);
    const glm::vec3 box_hi = c.origin + glm::vec3(5.0f, 10.0f, -60.0f);
    // Move the ground quad to the case's origin (outdoor_scene centres it on 0).
    for (scene::Vertex& v : s.vertices) v.position += c.origin;
    s.bounds = {};
    for (scene::Primitive& p : s.primitives) {
      p.bounds = {};
      for (uint32_t i = 0; i < p.vertex_count; ++i) p.bounds.extend(s.vertices[size_t(p.vertex_offset) + i].position);
      s.bounds.extend(p.bounds);
    }
    test::add_closed_box(s, box_lo, box_hi, glm::vec3(0.6f, 0.3f, 0.1f));
    r.load_scene(s);
    renderer::FrameSettings settings;
    settings.width = 640;
    settings.height = 480;
    const glm::vec3 eye = c.origin + glm::vec3(0.0f, 40.0f, 0.0f);
    const scene::ViewSetup view = test::look(eye, -22.0f, 0.0f, 40.0f, 4.0f / 3.0f);
    const renderer::Frame f = r.render(view, settings);

    // Rays in double precision, relative to the eye: far from the world origin a
    // float unprojection loses the direction to cancellation.
    glm::dmat4 view_rotation(view.view);
    view_rotation[3] = glm::dvec4(0.0, 0.0, 0.0, 1.0);
    const glm::dmat4 inverse_vp = glm::inverse(glm::dmat4(view.projection) * view_rotation);
    const auto ray = [&](uint32_t x, uint32_t y) {
      const glm::dvec4 ndc((double(x) + 0.5) / f.width * 2.0 - 1.0, (double(y) + 0.5) / f.height * 2.0 - 1.0, 0.5, 1.0);
      const glm::dvec4 p = inverse_vp * ndc;
      return glm::normalize(glm::dvec3(p) / p.w);
    };
    scene::Aabb box;
    box.extend(box_lo);
    box.extend(box_hi);
    // Which pixel centres' rays meet the box, and where: pixels next to the box's
    // silhouette are left out (a centre ray grazing an edge may meet either surface).
    std::vector<std::optional<test::BoxHit>> hits(size_t(f.width) * f.height);
    std::vector<glm::dvec3> dirs(hits.size());
    for (uint32_t y = 0; y < f.height; ++y)
      for (uint32_t x = 0; x < f.width; ++x) {
        const size_t i = size_t(y) * f.width + x;
        dirs[i] = ray(x, y);
        hits[i] = test::intersect_box(eye, glm::vec3(dirs[i]), box);
      }
    const auto near_silhouette = [&](uint32_t x, uint32_t y) {
      const bool centre = hits[size_t(y) * f.width + x].has_value();
      for (uint32_t yy = std::max(y, 1u) - 1; yy <= std::min(y + 1, f.height - 1); ++yy)
        for (uint32_t xx = std::max(x, 1u) - 1; xx <= std::min(x + 1, f.width - 1); ++xx)
          if (hits[size_t(yy) * f.width + xx].has_value() != centre) return true;
      return false;
    };
    Errors e;
    for (uint32_t y = 0; y < f.height; ++y)
      for (uint32_t x = 0; x < f.width; ++x) {
        const size_t i = size_t(y) * f.width + x;
        const float d = f.distance[i];
        const glm::dvec3 dir = dirs[i];
        if (near_silhouette(x, y)) continue;
        if (const auto& hit = hits[i]) {
          const glm::dvec3 p = glm::dvec3(eye) + dir * double(hit->distance);
          const double base = p.y - double(c.origin.y);
          if (hit->normal.z > 0.5f && base < 0.6) {
            ++e.low_box_pixels;
            const double tolerance = 0.01 * double(hit->distance) / 100.0;
            const double ratio = std::abs(double(d) - double(hit->distance)) / tolerance;
            // A pixel that shows the ground in front of the box, or anything other
            // than the box face, is off by far more than the tolerance.
            if (ratio > 1.0) ++e.low_box_hidden;
            e.worst_box_ratio = std::max(e.worst_box_ratio, ratio);
          }
          ++e.box;
          continue;
        }
        if (!std::isfinite(d)) continue;
        const double ground_y = (glm::dvec3(eye) + dir * double(d)).y - double(c.origin.y);
        const double ratio = std::abs(ground_y) / (0.01 * double(d) / 100.0);
        if (ratio > e.worst_ground_ratio) {
          e.worst_ground_ratio = ratio;
          e.worst_ground_y = ground_y;
        }
        ++e.ground;
      }
    std::printf(
        "%s: %zu ground pixels, worst |y| %.4f m (%.2f x the 1 cm / 100 m limit); %zu low box pixels, "
        "%zu hidden or off, worst %.2f x the limit\n",
        c.name, e.ground, e.worst_ground_y, e.worst_ground_ratio, e.low_box_pixels, e.low_box_hidden,
        e.worst_box_ratio);
    return e;
  }
};

TEST_P(LargeGroundTest, DistancesPutTheGroundAtZeroAndShowTheBoxBase) {
  const Errors e = measure(GetParam());
  ASSERT_GT(e.ground, 120000u);
  ASSERT_GT(e.low_box_pixels, 15u);
  EXPECT_LE(e.worst_ground_ratio, 1.0) << "a ground pixel off y = 0 by " << e.worst_ground_y << " m";
  EXPECT_EQ(e.low_box_hidden, 0u) << "pixels of the box's lowest 0.6 m hidden by the ground or misplaced";
}

INSTANTIATE_TEST_SUITE_P(
    Sizes, LargeGroundTest,
    ::testing::Values(Case{"800 m quad", 400.0f, glm::vec3(0.0f)}, Case{"40 km quad", 20000.0f, glm::vec3(0.0f)},
                      Case{"40 km quad 3 km from the origin", 20000.0f, glm::vec3(3000.0f, 0.0f, -2000.0f)}),
    [](const auto& param) { return std::to_string(param.index); });

}  // namespace
}  // namespace skyglass
