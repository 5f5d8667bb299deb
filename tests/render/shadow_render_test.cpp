// The sun's shadow on lavapipe, validation on, against geometry computed on the
// CPU: a unit cube on a ground plane, plain lighting (so the direct term is the
// only thing a shadow changes), rendered with and without shadows. A ground or
// box pixel is in shadow exactly where the ray from its surface point towards
// the sun meets the cube (test::intersect_box).
//   * outline: with the hard filter no pixel disagrees farther than 1.5 px from
//     the analytic outline, for a cube in each of the four cascades, at several
//     sun elevations and azimuths;
//   * no acne: at sun elevations 5..90 degrees, no lit ground or box pixel is
//     darkened (the filters' own penumbra aside);
//   * stability: a camera moving 1 cm per frame for 30 frames moves the shadow
//     on the ground by less than half a pixel from frame to frame;
//   * a MASK caster whose coverage is under its cutoff casts nothing, one above it casts.
#include "atmosphere_render_support.hpp"
#include "engine/io/png.hpp"
#include "engine/renderer/renderer.hpp"
#include "outdoor_scene.hpp"
#include "ray_box.hpp"
#include "tests/support/vulkan_test.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace skyglass {
namespace {

constexpr uint32_t k_width = 640, k_height = 360;

glm::vec3 sun_at(float elevation_deg, float azimuth_deg) {
  const float e = glm::radians(elevation_deg), a = glm::radians(azimuth_deg);
  return glm::vec3(std::cos(e) * std::sin(a), std::sin(e), -std::cos(e) * std::cos(a));
}

scene::Aabb cube_at(float distance_m, float size_m = 1.0f) {
  scene::Aabb b;
  b.extend(glm::vec3(-0.5f * size_m, 0.0f, -distance_m - 0.5f * size_m));
  b.extend(glm::vec3(0.5f * size_m, size_m, -distance_m + 0.5f * size_m));
  return b;
}

struct Shot {
  renderer::Frame lit, shadowed;
  scene::ViewSetup view;
};

class ShadowRender : public test::VulkanTest {
 protected:
  Shot shoot(const scene::Scene& s, const scene::ViewSetup& view, glm::vec3 sun, ShadowFilter filter) {
    renderer::Renderer r(ctx());
    r.load_scene(s);
    renderer::FrameSettings settings;
    settings.width = k_width;
    settings.height = k_height;
    settings.sun_direction = sun;
    settings.shadows.filter = filter;
    Shot shot;
    shot.view = view;
    shot.lit = r.render(view, settings);
    settings.shadows.enabled = true;
    shot.shadowed = r.render(view, settings);
    return shot;
  }
};

// Per pixel: the shadowed frame over the unshadowed one (green channel), and
// where the surface point is (from the distance output).
struct PixelShadow {
  bool surface = false;
  float ratio = 1.0f;
  glm::vec3 point{0.0f};
};

std::vector<PixelShadow> per_pixel(const Shot& shot) {
  std::vector<PixelShadow> out(size_t(k_width) * k_height);
  const glm::mat4 inverse_vp = glm::inverse(shot.view.projection * shot.view.view);
  for (uint32_t y = 0; y < k_height; ++y)
    for (uint32_t x = 0; x < k_width; ++x) {
      const size_t i = size_t(y) * k_width + x;
      const float d = shot.lit.distance[i];
      if (!std::isfinite(d)) continue;
      PixelShadow& p = out[i];
      p.surface = true;
      const float a = shot.lit.radiance[4 * i + 1], b = shot.shadowed.radiance[4 * i + 1];
      p.ratio = a > 0.0f ? b / a : 1.0f;
      p.point = shot.view.position + test::pixel_ray(inverse_vp, shot.view.position, x, y, k_width, k_height) * d;
    }
  return out;
}

// In the cube's shadow: the surface point's ray towards the sun meets the cube
// (a point on the cube's own faces counts when the ray leaves through the cube).
bool in_analytic_shadow(glm::vec3 point, glm::vec3 sun, const scene::Aabb& cube, glm::vec3 normal_hint) {
  const glm::vec3 start = point + normal_hint * 1e-3f + sun * 1e-3f;
  if (glm::dot(normal_hint, sun) <= 0.0f) return true;  // facing away: in its own shade
  return test::intersect_box(start, sun, cube).has_value();
}

struct OutlineResult {
  size_t shadowed = 0, expected_shadowed = 0, disagree_far = 0, checked = 0;
  /// Darkened pixels expected lit whose 8 neighbours are all rendered lit: acne
  /// specks (the isolated-pixel measure of the texture-filtering tests).
  size_t isolated_dark = 0;
};

// Pixels whose 3x3 neighbourhood (every pixel within 1.5 px) holds both expected
// states lie on the outline; any other disagreement is an error.
// With SKYGLASS_SHADOW_TEST_DUMP=DIR: the shadowed frame's green channel, with
// disagreements away from the outline in red and expected shadow in blue.
void dump(const Shot& shot, const std::vector<int>& expected, const std::vector<uint8_t>& wrong, float threshold) {
  static int serial = 0;
  const char* dir = std::getenv("SKYGLASS_SHADOW_TEST_DUMP");
  if (!dir) return;
  std::vector<uint8_t> rgba(size_t(k_width) * k_height * 4);
  for (size_t i = 0; i < size_t(k_width) * k_height; ++i) {
    const float g = std::min(shot.shadowed.radiance[4 * i + 1] / 2.0f, 1.0f);
    rgba[4 * i + 0] = wrong[i] ? 255 : uint8_t(g * 200.0f);
    rgba[4 * i + 1] = wrong[i] ? 0 : uint8_t(g * 200.0f);
    rgba[4 * i + 2] = expected[i] == 1 ? 255 : uint8_t(g * 200.0f);
    rgba[4 * i + 3] = 255;
  }
  (void)threshold;
  io::write_png(std::filesystem::path(dir) / ("shadow_" + std::to_string(serial++) + ".png"), k_width, k_height, rgba);
}

OutlineResult compare_outline(const Shot& shot, glm::vec3 sun, const scene::Aabb& cube, float threshold) {
  const std::vector<PixelShadow> px = per_pixel(shot);
  std::vector<int> expected(px.size(), -1);
  for (size_t i = 0; i < px.size(); ++i) {
    if (!px[i].surface) continue;
    const glm::vec3 p = px[i].point;
    // Surface normal: the ground (y = 0) or the cube face the point lies on.
    glm::vec3 n(0.0f, 1.0f, 0.0f);
    if (p.y > 1e-3f) {
      const glm::vec3 c = cube.center(), h = cube.extent() * 0.5f, q = (p - c) / h;
      const glm::vec3 aq = glm::abs(q);
      n = aq.x >= aq.y && aq.x >= aq.z ? glm::vec3(glm::sign(q.x), 0, 0)
          : aq.y >= aq.z               ? glm::vec3(0, glm::sign(q.y), 0)
                                       : glm::vec3(0, 0, glm::sign(q.z));
    }
    // A face turned from the sun, or lit at less than 9 degrees, has (next to)
    // no direct light for a shadow to take away; a face's bottom pixel meets the
    // ground, which a filter's footprint of a texel or two on either side of the
    // contact blends in (the contact band: 2 cm, or a pixel's height where that is more).
    const float pixel_m = glm::length(p - shot.view.position) * 2.0f * std::tan(glm::radians(30.0f)) / float(k_height);
    if (glm::dot(n, sun) < 0.15f || (p.y > 1e-3f && p.y < std::max(0.02f, 1.5f * pixel_m))) continue;
    expected[i] = in_analytic_shadow(p, sun, cube, n) ? 1 : 0;
  }
  OutlineResult r;
  std::vector<uint8_t> wrong(px.size(), 0);
  for (uint32_t y = 1; y + 1 < k_height; ++y)
    for (uint32_t x = 1; x + 1 < k_width; ++x) {
      const size_t i = size_t(y) * k_width + x;
      if (expected[i] < 0) continue;
      bool edge = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int e = expected[size_t(int(y) + dy) * k_width + size_t(int(x) + dx)];
          edge |= e != expected[i];
        }
      const bool shadowed = px[i].ratio < threshold;
      r.shadowed += shadowed;
      r.expected_shadowed += expected[i] == 1;
      if (edge) continue;
      ++r.checked;
      wrong[i] = shadowed != (expected[i] == 1);
      r.disagree_far += wrong[i];
      if (shadowed && expected[i] == 0) {
        bool alone = true;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            if ((dx || dy) && px[size_t(int(y) + dy) * k_width + size_t(int(x) + dx)].ratio < threshold) alone = false;
        r.isolated_dark += alone;
      }
    }
  if (r.disagree_far > 0) dump(shot, expected, wrong, threshold);
  return r;
}

scene::Scene cube_scene(const scene::Aabb& cube) {
  scene::Scene s = test::outdoor_scene(200.0f, {});
  test::add_closed_box(s, cube.min, cube.max, glm::vec3(0.7f, 0.7f, 0.7f));
  return s;
}

// Cube distances that put it in cascade 0, 1, 2 and 3 of the default splits
// (0.1 .. 150 m, lambda 0.75: 9.9, 21.7, 46.3 m), the far ones larger so that
// their shadows span enough pixels to have an inside.
struct Placement {
  float distance_m, size_m;
};
constexpr Placement k_placements[] = {{5.0f, 1.0f}, {15.0f, 1.0f}, {32.0f, 2.0f}, {70.0f, 5.0f}};

TEST_F(ShadowRender, HardShadowOutlineMatchesTheProjectedCubeInEveryCascade) {
  for (const Placement& place : k_placements)
    for (const auto& [elevation, azimuth] : {std::pair{25.0f, 40.0f}, {50.0f, 150.0f}, {70.0f, 260.0f}}) {
      const scene::Aabb cube = cube_at(place.distance_m, place.size_m);
      const glm::vec3 sun = sun_at(elevation, azimuth);
      const float eye_height = std::max(2.0f, place.distance_m * 0.4f);
      const scene::ViewSetup view =
          test::look(glm::vec3(0.0f, eye_height, 0.0f), -glm::degrees(std::atan2(eye_height, place.distance_m)), 0.0f,
                     60.0f, 16.0f / 9.0f);
      const Shot shot = shoot(cube_scene(cube), view, sun, ShadowFilter::Hard);
      const OutlineResult r = compare_outline(shot, sun, cube, 0.7f);
      std::printf(
          "cube at %.0f m, sun %.0f/%.0f deg: %zu shadowed (%zu expected), %zu of %zu away from the "
          "outline disagree\n",
          place.distance_m, elevation, azimuth, r.shadowed, r.expected_shadowed, r.disagree_far, r.checked);
      EXPECT_GT(r.expected_shadowed, 30u) << "the view must show the shadow";
      EXPECT_EQ(r.disagree_far, 0u) << "cube at " << place.distance_m << " m, sun " << elevation << "/" << azimuth;
    }
}

TEST_F(ShadowRender, LitSurfacesShowNoAcneAtAnySunElevation) {
  const scene::Aabb cube = cube_at(6.0f);
  const scene::ViewSetup view = test::look(glm::vec3(1.5f, 2.5f, 0.0f), -22.0f, -8.0f, 60.0f, 16.0f / 9.0f);
  for (const ShadowFilter filter : {ShadowFilter::Hard, ShadowFilter::Pcf, ShadowFilter::Pcss})
    for (const float elevation : {5.0f, 10.0f, 20.0f, 45.0f, 70.0f, 90.0f}) {
      const glm::vec3 sun = sun_at(elevation, 200.0f);
      const Shot shot = shoot(cube_scene(cube), view, sun, filter);
      const OutlineResult r = compare_outline(shot, sun, cube, 0.98f);
      std::printf(
          "filter %d, sun %.0f deg: %zu isolated dark pixels; %zu of %zu lit or shadowed pixels away from "
          "the outline disagree\n",
          int(filter), elevation, r.isolated_dark, r.disagree_far, r.checked);
      EXPECT_EQ(r.isolated_dark, 0u) << "filter " << int(filter) << ", sun " << elevation << " deg";
      // The hard filter has no penumbra: every pixel off the outline is right. The
      // soft ones blur the edge over their kernel, which a grazing sun stretches
      // along the ground beyond the 1.5 px band (a real sun's penumbra does too).
      if (filter == ShadowFilter::Hard) {
        EXPECT_EQ(r.disagree_far, 0u) << "sun " << elevation << " deg";
      }
    }
}

// The shadow edge's mean offset from the analytic outline, in pixels (positive:
// the rendered shadow is larger): the pixels on the wrong side, over the
// outline's length. Measured against the outline, not in the image, so the
// camera's own motion (pixel rows sweeping over the ground) does not count.
double edge_offset_px(const Shot& shot, glm::vec3 sun, const scene::Aabb& cube) {
  const std::vector<PixelShadow> px = per_pixel(shot);
  std::vector<int> expected(px.size(), -1);
  for (size_t i = 0; i < px.size(); ++i)
    if (px[i].surface && px[i].point.y < 1e-3f)  // the ground only
      expected[i] = in_analytic_shadow(px[i].point, sun, cube, glm::vec3(0.0f, 1.0f, 0.0f)) ? 1 : 0;
  long wrong = 0, outline = 0;
  for (uint32_t y = 1; y + 1 < k_height; ++y)
    for (uint32_t x = 1; x + 1 < k_width; ++x) {
      const size_t i = size_t(y) * k_width + x;
      if (expected[i] < 0) continue;
      const bool shadowed = px[i].ratio < 0.7f;
      if (shadowed && expected[i] == 0) ++wrong;
      if (!shadowed && expected[i] == 1) --wrong;
      // Pixels with a 4-neighbour on the other side: twice the outline's length.
      for (const auto& [dx, dy] : {std::pair{1, 0}, {0, 1}}) {
        const int e = expected[size_t(int(y) + dy) * k_width + size_t(int(x) + dx)];
        if (e >= 0 && e != expected[i]) ++outline;
      }
    }
  return outline > 0 ? double(wrong) / double(outline) : 0.0;
}

TEST_F(ShadowRender, AMovingCameraLeavesTheShadowStill) {
  const scene::Aabb cube = cube_at(6.0f);
  const glm::vec3 sun = sun_at(35.0f, 120.0f);
  renderer::Renderer r(ctx());
  r.load_scene(cube_scene(cube));
  renderer::FrameSettings off;
  off.width = k_width;
  off.height = k_height;
  off.sun_direction = sun;
  off.shadows.filter = ShadowFilter::Hard;
  renderer::FrameSettings on = off;
  on.shadows.enabled = true;
  // Texels of about 5 cm at the cube, more than a pixel's footprint on the ground
  // there: cascades that slid with the camera would move the edge by up to a texel.
  on.shadows.resolution = 512;
  std::vector<double> offsets;
  for (int frame = 0; frame < 30; ++frame) {
    Shot shot;
    shot.view =
        test::look(glm::vec3(0.01f * float(frame), 2.5f, -0.01f * float(frame)), -20.0f, 0.0f, 60.0f, 16.0f / 9.0f);
    shot.lit = r.render(shot.view, off);
    shot.shadowed = r.render(shot.view, on);
    offsets.push_back(edge_offset_px(shot, sun, cube));
  }
  double worst = 0.0, largest = 0.0;
  for (size_t i = 0; i < offsets.size(); ++i) {
    largest = std::max(largest, std::abs(offsets[i]));
    if (i > 0) worst = std::max(worst, std::abs(offsets[i] - offsets[i - 1]));
  }
  std::printf("shadow edge offset from the analytic outline: at most %.3f px, changing by at most %.3f px per frame\n",
              largest, worst);
  EXPECT_LT(worst, 0.5);
  EXPECT_LT(largest, 1.5);
}

TEST_F(ShadowRender, AMaskCasterCastsOnlyWhereItsCoverageReachesTheCutoff) {
  for (const float alpha : {0.3f, 0.8f}) {
    scene::Scene s = test::outdoor_scene(200.0f, {});
    // An upright MASK panel (cutoff 0.5) between the sun and the ground.
    scene::Material panel;
    panel.base_color_factor = glm::vec4(0.2f, 0.6f, 0.2f, alpha);
    panel.alpha_mode = scene::AlphaMode::Mask;
    panel.alpha_cutoff = 0.5f;
    panel.double_sided = true;
    s.materials.push_back(panel);
    const glm::vec3 q[4] = {{-1.0f, 0.5f, -6.0f}, {1.0f, 0.5f, -6.0f}, {1.0f, 2.0f, -6.0f}, {-1.0f, 2.0f, -6.0f}};
    test::add_quad(s, q, glm::vec3(0.0f, 0.0f, 1.0f), uint32_t(s.materials.size() - 1));
    const glm::vec3 sun = sun_at(40.0f, 180.0f);  // from the south, behind the camera: the shadow falls north
    const scene::ViewSetup view = test::look(glm::vec3(0.0f, 3.0f, 0.0f), -30.0f);
    const std::vector<PixelShadow> px = per_pixel(shoot(s, view, sun, ShadowFilter::Hard));
    size_t dark = 0;
    for (const PixelShadow& p : px) dark += p.surface && p.point.y < 1e-3f && p.ratio < 0.7f;
    std::printf("MASK panel of coverage %.1f: %zu shadowed ground pixels\n", alpha, dark);
    if (alpha < 0.5f)
      EXPECT_EQ(dark, 0u);
    else
      EXPECT_GT(dark, 500u);
  }
}

}  // namespace
}  // namespace skyglass
