// The fast sky path (per-frame sky-view LUT + aerial-perspective froxels)
// against the full per-pixel Bruneton evaluation on fixed views: its error at
// the default sizes is bounded and shrinks as the tables grow; its two nodes
// are skipped while camera and sun stay put; above the atmosphere the full path
// serves the frame. (The extremes matrix runs on it in atmosphere_render_test.)
#include "atmosphere_render_support.hpp"
#include "engine/renderer/renderer.hpp"
#include "engine/sun/solar_position.hpp"
#include "outdoor_scene.hpp"
#include "tests/support/vulkan_test.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace skyglass {
namespace {

using test::atmosphere_settings;
using test::look;
using test::luminance;
using test::pixel;

// Ground, three walls from 50 m to 2 km, and a half-transparent (BLEND) pane at
// 20 m: surfaces, transparent fragments, sky and ground beyond the scene in one frame.
scene::Scene street_scene() {
  scene::Scene s = test::outdoor_scene(20000.0f, {{50.0f, 12.0f, 8.0f, glm::vec3(0.5f)},
                                                  {400.0f, 150.0f, 40.0f, glm::vec3(0.6f, 0.3f, 0.1f)},
                                                  {2000.0f, 600.0f, 150.0f, glm::vec3(0.3f, 0.4f, 0.3f)},
                                                  {20.0f, 3.0f, 4.0f, glm::vec3(0.2f, 0.4f, 0.8f)}});
  scene::Material& pane = s.materials.back();
  pane.alpha_mode = scene::AlphaMode::Blend;
  pane.base_color_factor.a = 0.5f;
  return s;
}

struct FixedView {
  const char* name;
  glm::vec3 eye;
  float pitch, yaw, sun_elevation, sun_azimuth;
};

// Street level toward a low sun, noon sideways, dusk away from the sun, and a
// 1 km-high camera looking down at the scene.
constexpr FixedView k_views[] = {
    {"street, sun 10 deg ahead", {0, 1.5f, 0}, 3.0f, 0.0f, 10.0f, 15.0f},
    {"street, noon", {0, 1.5f, 0}, 10.0f, 30.0f, 60.0f, 120.0f},
    {"street, dusk behind", {0, 1.5f, 0}, 2.0f, 0.0f, 1.0f, 180.0f},
    {"1 km up, looking down", {0, 1000.0f, 500.0f}, -25.0f, 0.0f, 30.0f, 60.0f},
};

struct PathError {
  double background_rel = 0;  ///< mean |L_fast - L_full| / L_full over background (sky and far ground) pixels
  double nrmse = 0;           ///< RMSE over all pixels and channels / mean radiance of the full frame
};

PathError compare(const renderer::Frame& full, const renderer::Frame& fast) {
  PathError e;
  double sq = 0, sum = 0, rel = 0;
  size_t background = 0;
  for (uint32_t y = 0; y < full.height; ++y)
    for (uint32_t x = 0; x < full.width; ++x) {
      const glm::dvec3 a = pixel(full, x, y), b = pixel(fast, x, y);
      const glm::dvec3 d = b - a;
      sq += glm::dot(d, d);
      sum += a.r + a.g + a.b;
      if (std::isinf(full.distance[size_t(y) * full.width + x])) {
        rel += std::abs(luminance(b) - luminance(a)) / std::max(luminance(a), 1e-30);
        ++background;
      }
    }
  const double n = double(full.width) * full.height * 3.0;
  e.nrmse = std::sqrt(sq / n) / std::max(sum / n, 1e-30);
  e.background_rel = background ? rel / double(background) : 0.0;
  return e;
}

class FastSkyTest : public test::VulkanTest {
 protected:
  void SetUp() override {
    test::VulkanTest::SetUp();
    renderer_ = std::make_unique<renderer::Renderer>(ctx());
    renderer_->load_scene(street_scene());
  }
  void TearDown() override {
    renderer_.reset();
    test::VulkanTest::TearDown();
  }
  static renderer::FrameSettings settings_for(const FixedView& v) {
    renderer::FrameSettings s = atmosphere_settings(160, 90);
    s.sun_direction = sun::sun_direction(v.sun_elevation, v.sun_azimuth);
    s.sun_disc = false;  // analytic on both paths; its radiance would swamp the statistics
    return s;
  }
  renderer::Frame render(const FixedView& v, renderer::FrameSettings s) {
    return renderer_->render(look(v.eye, v.pitch, v.yaw, 60.0f, 16.0f / 9.0f), s);
  }
  std::unique_ptr<renderer::Renderer> renderer_;
};

renderer::FastSkySettings scaled_sizes(double factor) {
  renderer::FastSkySettings f;
  const auto scale = [&](uint32_t n) { return std::max(2u, uint32_t(std::lround(n * factor))); };
  f.sky_view_width = scale(f.sky_view_width);
  f.sky_view_height = scale(f.sky_view_height / 2) * 2;
  f.froxels = {scale(f.froxels.x), scale(f.froxels.y), scale(f.froxels.z)};
  return f;
}

// Bounds at the default sizes (192 x 108 sky view, 32^3 froxels), 160 x 90 frames.
constexpr double k_max_background_rel = 0.002;  // measured 0.00035-0.00085 on lavapipe
constexpr double k_max_nrmse = 0.01;            // measured 0.0011-0.0028

TEST_F(FastSkyTest, MatchesTheFullPathAndConvergesAsTheTablesGrow) {
  const double factors[] = {0.25, 1.0, 2.0};
  for (const FixedView& v : k_views) {
    renderer::FrameSettings s = settings_for(v);
    const renderer::Frame full = render(v, s);
    ASSERT_FALSE(full.fast_sky);
    PathError errors[3];
    for (int i = 0; i < 3; ++i) {
      s.sky_path = skyglass::SkyPath::Fast;
      s.fast_sky = scaled_sizes(factors[i]);
      const renderer::Frame fast = render(v, s);
      ASSERT_TRUE(fast.fast_sky) << v.name;
      ASSERT_TRUE(fast.has_transparency);
      errors[i] = compare(full, fast);
      std::printf("%-26s sky view %3ux%3u, froxels %2u^3: background luminance rel. error %.5f, image NRMSE %.5f\n",
                  v.name, s.fast_sky.sky_view_width, s.fast_sky.sky_view_height, s.fast_sky.froxels.x,
                  errors[i].background_rel, errors[i].nrmse);
    }
    EXPECT_LT(errors[1].background_rel, k_max_background_rel) << v.name;
    EXPECT_LT(errors[1].nrmse, k_max_nrmse) << v.name;
    // Converging: each growth of the tables lowers both errors.
    EXPECT_LT(errors[1].background_rel, errors[0].background_rel) << v.name;
    EXPECT_LT(errors[2].background_rel, errors[1].background_rel) << v.name;
    EXPECT_LT(errors[1].nrmse, errors[0].nrmse) << v.name;
    EXPECT_LT(errors[2].nrmse, errors[1].nrmse) << v.name;
  }
}

bool ran(const renderer::Frame& f, const std::string& name) {
  return std::any_of(f.stats.passes.begin(), f.stats.passes.end(), [&](const auto& p) { return p.name == name; });
}
bool skipped(const renderer::Frame& f, const std::string& name) {
  return std::find(f.stats.skipped.begin(), f.stats.skipped.end(), name) != f.stats.skipped.end();
}

TEST_F(FastSkyTest, TablesRebuildOnlyWhenCameraOrSunChange) {
  const FixedView& v = k_views[0];
  renderer::FrameSettings s = settings_for(v);
  s.sky_path = skyglass::SkyPath::Fast;
  const renderer::Frame first = render(v, s);
  EXPECT_TRUE(ran(first, "fast_sky.sky_view"));
  EXPECT_TRUE(ran(first, "fast_sky.aerial_perspective"));
  // Same camera, same sun: both nodes skipped, the precomputed LUTs too, same picture.
  const renderer::Frame same = render(v, s);
  EXPECT_TRUE(skipped(same, "fast_sky.sky_view"));
  EXPECT_TRUE(skipped(same, "fast_sky.aerial_perspective"));
  for (const auto& p : same.stats.passes) EXPECT_EQ(p.name.rfind("atmosphere.", 0), std::string::npos) << p.name;
  EXPECT_EQ(first.radiance, same.radiance);
  // Turning the camera: the froxels follow the view, the sky view (position only) stays.
  FixedView turned = v;
  turned.yaw += 20.0f;
  const renderer::Frame turn = render(turned, s);
  EXPECT_TRUE(skipped(turn, "fast_sky.sky_view"));
  EXPECT_TRUE(ran(turn, "fast_sky.aerial_perspective"));
  // Moving the sun rebuilds both (and no precomputed LUT).
  s.sun_direction = sun::sun_direction(12.0, 15.0);
  const renderer::Frame sun_moved = render(turned, s);
  EXPECT_TRUE(ran(sun_moved, "fast_sky.sky_view"));
  EXPECT_TRUE(ran(sun_moved, "fast_sky.aerial_perspective"));
  for (const auto& p : sun_moved.stats.passes) EXPECT_EQ(p.name.rfind("atmosphere.", 0), std::string::npos) << p.name;
  // Moving the camera rebuilds both.
  FixedView moved = turned;
  moved.eye.x += 10.0f;
  const renderer::Frame move = render(moved, s);
  EXPECT_TRUE(ran(move, "fast_sky.sky_view"));
  EXPECT_TRUE(ran(move, "fast_sky.aerial_perspective"));
}

TEST_F(FastSkyTest, AboveTheAtmosphereTheFullPathServesTheFrame) {
  const FixedView orbit{"orbit", {0, 200000.0f, 0}, -60.0f, 0.0f, 30.0f, 0.0f};
  renderer::FrameSettings s = settings_for(orbit);
  const renderer::Frame full = render(orbit, s);
  s.sky_path = skyglass::SkyPath::Fast;
  const renderer::Frame fast = render(orbit, s);
  EXPECT_FALSE(fast.fast_sky);
  EXPECT_FALSE(ran(fast, "fast_sky.sky_view"));
  EXPECT_FALSE(ran(fast, "fast_sky.aerial_perspective"));
  EXPECT_EQ(full.radiance, fast.radiance);  // the same pipeline: bit-identical
  // Back inside (10 km up): the fast path again.
  const FixedView inside{"10 km", {0, 10000.0f, 0}, -30.0f, 0.0f, 30.0f, 0.0f};
  EXPECT_TRUE(render(inside, s).fast_sky);
}

// Every transparency technique shades its fragments with the froxels' aerial
// perspective on the fast path (transparent_surface.glsl's fast variant).
TEST_F(FastSkyTest, EveryTransparencyTechniqueTakesTheFastPath) {
  const FixedView& v = k_views[0];
  for (skyglass::Transparency t :
       {skyglass::Transparency::Forward, skyglass::Transparency::Wboit,
        skyglass::Transparency::LinkedList, skyglass::Transparency::Reference}) {
    renderer::FrameSettings s = settings_for(v);
    s.width = 64;
    s.height = 36;
    s.transparency.technique = t;
    const renderer::Frame full = render(v, s);
    s.sky_path = skyglass::SkyPath::Fast;
    const renderer::Frame fast = render(v, s);
    ASSERT_TRUE(fast.has_transparency);
    const PathError e = compare(full, fast);
    EXPECT_LT(e.nrmse, k_max_nrmse) << passes::technique_name(t);
    EXPECT_GT(e.nrmse, 0.0) << passes::technique_name(t) << ": the fast path must differ a little";
  }
}

TEST_F(FastSkyTest, BadTableSizesAreRejectedWithAMessage) {
  renderer::FrameSettings s = settings_for(k_views[0]);
  s.sky_path = skyglass::SkyPath::Fast;
  s.fast_sky.sky_view_height = 107;
  EXPECT_THROW(render(k_views[0], s), std::invalid_argument);
  s.fast_sky = {};
  s.fast_sky.froxels.z = 1;
  EXPECT_THROW(render(k_views[0], s), std::invalid_argument);
}

}  // namespace
}  // namespace skyglass
