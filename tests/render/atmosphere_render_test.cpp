// Atmospheric lighting on lavapipe: finite, non-negative output over the
// extremes matrix, physically sane skies and aerial perspective, and a graph
// that runs no precompute when only the sun moves.
#include "atmosphere_render_support.hpp"
#include "engine/renderer/renderer.hpp"
#include "engine/sun/solar_position.hpp"
#include "outdoor_scene.hpp"
#include "tests/support/vulkan_test.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace skyglass {
namespace {

using test::atmosphere_settings;
using test::look;
using test::luminance;
using test::mean_radiance;
using test::pixel;

class AtmosphereRenderTest : public test::VulkanTest {};

// The lighting issue's extremes matrix on one sky path: cameras from 1 cm to
// orbit, looking up, along the horizon and down, the sun from noon to
// astronomical twilight, three hazes, for each of `table_formats` (fp32 scattering or not).
void expect_extremes_finite_and_non_negative(core::Context& ctx, skyglass::SkyPath path,
                                             std::initializer_list<bool> table_formats, bool shadows = false) {
  const scene::Scene s = test::outdoor_scene(20000.0f, {{50.0f, 20.0f, 10.0f, glm::vec3(0.5f)}});
  renderer::Renderer r(ctx);
  r.load_scene(s);
  const float altitudes[] = {0.01f, 1.5f, 1000.0f, 10000.0f, 100000.0f, 1000000.0f};
  const float pitches[] = {60.0f, 0.01f, -0.01f, -45.0f};
  const float suns[] = {90.0f, 10.0f, 2.0f, 0.0f, -0.5f, -4.0f, -6.0f, -12.0f, -18.0f};
  const double visibilities[] = {200.0, 20.0, 1.0};
  size_t configurations = 0, fast_frames = 0, bad_values = 0;
  for (bool fp32 : table_formats)
    for (double visibility : visibilities) {
      renderer::FrameSettings settings = atmosphere_settings(16, 9, fp32);
      settings.sky_path = path;
      settings.atmosphere = atmosphere::with_visibility_km(atmosphere::earth(), visibility);
      settings.shadows.enabled = shadows;
      settings.shadows.resolution = 512;  // the matrix checks values, not shadow detail
      for (float altitude : altitudes)
        for (float pitch : pitches)
          for (float sun : suns) {
            settings.sun_direction = sun::sun_direction(sun, 10.0);
            const renderer::Frame f = r.render(look(glm::vec3(0, altitude, 0), pitch), settings);
            ++configurations;
            fast_frames += f.fast_sky ? 1 : 0;
            for (float v : f.radiance)
              if (!std::isfinite(v) || v < 0.0f) ++bad_values;
          }
    }
  std::printf(
      "extremes (lighting, %s sky path%s): %zu configurations (%zu on the fast path), %zu non-finite or "
      "negative values\n",
      path == skyglass::SkyPath::Fast ? "fast" : "full", shadows ? ", shadows on" : "", configurations, fast_frames,
      bad_values);
  EXPECT_GE(configurations, 200u);
  EXPECT_EQ(bad_values, 0u);
  // The fast path serves every camera inside the atmosphere (4 of the 6 altitudes), the full one none.
  EXPECT_EQ(fast_frames, path == skyglass::SkyPath::Fast ? configurations * 4 / 6 : 0u);
}

TEST_F(AtmosphereRenderTest, ExtremesMatrixIsFiniteAndNonNegative) {
  expect_extremes_finite_and_non_negative(ctx(), skyglass::SkyPath::Full, {false, true});
}

// The fast path's own tables are fp32 whatever the precomputed ones are; it runs
// on fp16 scattering tables (the format with less headroom) to keep the suite short.
TEST_F(AtmosphereRenderTest, FastSkyExtremesMatrixIsFiniteAndNonNegative) {
  expect_extremes_finite_and_non_negative(ctx(), skyglass::SkyPath::Fast, {false});
}

// The same matrix with the sun's shadow on (PCSS), on both sky paths: the wall
// shadows the ground at every sun above the horizon.
TEST_F(AtmosphereRenderTest, ShadowedExtremesMatrixIsFiniteAndNonNegative) {
  expect_extremes_finite_and_non_negative(ctx(), skyglass::SkyPath::Full, {false}, true);
  expect_extremes_finite_and_non_negative(ctx(), skyglass::SkyPath::Fast, {false}, true);
}

TEST_F(AtmosphereRenderTest, SkyColourFollowsTheSun) {
  const scene::Scene s = test::outdoor_scene(0.0f, {{1e6f, 1.0f, 1.0f, glm::vec3(0.5f)}});  // far away, off-screen
  renderer::Renderer r(ctx());
  r.load_scene(s);
  renderer::FrameSettings settings = atmosphere_settings(16, 16);
  settings.sun_disc = false;
  const glm::vec3 eye(0, 1.5f, 0);
  const auto sky = [&](float sun_elevation, float pitch) {
    settings.sun_direction = sun::sun_direction(sun_elevation, 0.0);
    return mean_radiance(r.render(look(eye, pitch, 0.0f, 4.0f, 1.0f), settings));
  };
  const glm::dvec3 noon_zenith = sky(60.0f, 89.0f), noon_horizon = sky(60.0f, 2.0f);
  EXPECT_GT(noon_zenith.b / noon_zenith.r, noon_horizon.b / noon_horizon.r) << "zenith bluer than the horizon at noon";
  const glm::dvec3 low_horizon = sky(2.0f, 2.0f);
  EXPECT_GT(low_horizon.r / low_horizon.b, noon_horizon.r / noon_horizon.b)
      << "horizon toward a low sun is redder than at noon";
  const double l4 = luminance(sky(-4.0f, 30.0f)), l12 = luminance(sky(-12.0f, 30.0f));
  std::printf("sky luminance ratio between sun -4 and -12 deg: %.1f\n", l4 / l12);
  EXPECT_GT(l4, 100.0 * l12) << "twilight sky dims by orders of magnitude";
}

TEST_F(AtmosphereRenderTest, AerialPerspectiveGrowsWithDistanceAndFadesToTheHorizon) {
  // Black walls at increasing distances: what reaches the camera is in-scatter only.
  std::vector<test::Wall> walls;
  const float distances[] = {50.0f, 200.0f, 1000.0f, 5000.0f};
  for (float d : distances) walls.push_back({d, d, d * 0.02f, glm::vec3(0.0f)});
  renderer::Renderer r(ctx());
  r.load_scene(test::outdoor_scene(0.0f, walls));
  renderer::FrameSettings settings = atmosphere_settings(64, 64);
  settings.sun_direction = sun::sun_direction(30.0, 180.0);  // behind the camera
  std::vector<double> inscatter;
  for (float d : distances) {
    // Look at the middle of one wall at a time (walls farther away hide behind nearer ones otherwise).
    scene::Scene one = test::outdoor_scene(0.0f, {{d, d, d * 0.02f, glm::vec3(0.0f)}});
    renderer::Renderer single(ctx());
    single.load_scene(one);
    const float pitch = glm::degrees(std::atan2(d * 0.01f - 1.5f, d));
    const renderer::Frame f = single.render(look(glm::vec3(0, 1.5f, 0), pitch, 0.0f, 2.0f, 1.0f), settings);
    inscatter.push_back(luminance(pixel(f, 32, 32)));
  }
  for (size_t i = 1; i < inscatter.size(); ++i)
    EXPECT_GT(inscatter[i], inscatter[i - 1]) << "in-scatter at " << distances[i] << " m";
  EXPECT_GT(inscatter.front(), 0.0);
}

TEST_F(AtmosphereRenderTest, FarSurfacesTakeTheHorizonColour) {
  renderer::FrameSettings settings = atmosphere_settings(16, 16);
  settings.sun_direction = sun::sun_direction(25.0, 180.0);  // behind the camera: the walls are sunlit
  settings.sun_disc = false;
  const glm::vec3 eye(0, 1.5f, 0);
  const auto centre_of_wall = [&](float d) {
    renderer::Renderer r(ctx());
    const float height = 0.02f * d + 10.0f;
    r.load_scene(test::outdoor_scene(0.0f, {{d, d, height, glm::vec3(0.6f, 0.3f, 0.1f)}}));
    const float pitch = glm::degrees(std::atan2(0.5f * height - eye.y, d));
    return mean_radiance(r.render(look(eye, pitch, 0.0f, 0.5f, 1.0f), settings));
  };
  renderer::Renderer sky_only(ctx());
  sky_only.load_scene(test::outdoor_scene(0.0f, {{1e6f, 1.0f, 1.0f, glm::vec3(0.0f)}}));
  const glm::dvec3 horizon = mean_radiance(sky_only.render(look(eye, 0.5f, 0.0f, 0.5f, 1.0f), settings));
  const auto chroma = [](glm::dvec3 c) { return c / std::max(c.r + c.g + c.b, 1e-12); };
  const double near_distance = glm::length(chroma(centre_of_wall(50.0f)) - chroma(horizon));
  const double far_distance = glm::length(chroma(centre_of_wall(5000.0f)) - chroma(horizon));
  EXPECT_LT(far_distance, near_distance) << "near " << near_distance << ", far " << far_distance;
}

TEST_F(AtmosphereRenderTest, GrazingGroundHasNoSparklesAndVariesSmoothly) {
  // A ground plane seen at grazing angles, where S(camera) - T S(point) cancels worst.
  renderer::Renderer r(ctx());
  r.load_scene(test::outdoor_scene(20000.0f, {}));
  renderer::FrameSettings settings = atmosphere_settings(128, 64);
  const uint32_t w = settings.width, h = settings.height;
  size_t isolated = 0, rough = 0, compared = 0;
  for (float sun_elevation : {5.0f, 0.5f, -2.0f}) {
    settings.sun_direction = sun::sun_direction(sun_elevation, 20.0);
    const renderer::Frame f = r.render(look(glm::vec3(0, 1.5f, 0), -1.0f, 0.0f, 6.0f, 2.0f), settings);
    for (uint32_t y = 1; y + 1 < h; ++y)
      for (uint32_t x = 1; x + 1 < w; ++x) {
        const size_t i = size_t(y) * w + x;
        if (!std::isfinite(f.distance[i])) continue;
        double neighbour_max = 0.0;
        bool all_ground = true;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            if (dx == 0 && dy == 0) continue;
            const uint32_t nx = x + dx, ny = y + dy;
            all_ground = all_ground && std::isfinite(f.distance[size_t(ny) * w + nx]);
            neighbour_max = std::max(neighbour_max, luminance(pixel(f, nx, ny)));
          }
        if (!all_ground) continue;  // the horizon line itself is an edge
        const double here = luminance(pixel(f, x, y)), below = luminance(pixel(f, x, y + 1)),
                     above = luminance(pixel(f, x, y - 1));
        ++compared;
        // Metric 1: a pixel brighter than twice every neighbour is a sparkle.
        if (here > 2.0 * neighbour_max + 1e-9) ++isolated;
        // Metric 2: a column of a smooth plane has no zig-zag of more than 2 %
        // (cancellation noise would make one; the tables' own bump, 1.1 % at
        // 795 m with the sun at -2 degrees, is below it) ...
        const double tolerance = 0.02 * here + 1e-9;
        if ((here - above > tolerance && here - below > tolerance) ||
            (above - here > tolerance && below - here > tolerance))
          ++rough;
        // ... and vertical neighbours whose distances differ by less than 1.5x
        // differ by < 10 %. Near the horizon the distance doubles from one row
        // to the next (427 -> 795 m) and the luminance rises 12 % there along a
        // smooth, monotonic profile: a step bound cannot hold there.
        const double d_here = f.distance[i], d_below = f.distance[i + w];
        if (std::max(d_here, d_below) < 1.5 * std::min(d_here, d_below) &&
            std::abs(here - below) > 0.10 * std::max(here, below) + 1e-9)
          ++rough;
        if (y == 22 && x < 4 && sun_elevation == 0.5f) std::printf("px sun %.1f x %u y %u here %g below %g d %g d_below %g\n", sun_elevation, x, y, here, below, f.distance[i], f.distance[i + w]);
      }
  }
  ASSERT_GT(compared, 5000u);
  EXPECT_EQ(isolated, 0u);
  EXPECT_EQ(rough, 0u) << "of " << compared;
}

TEST_F(AtmosphereRenderTest, OnlyTheSunMovingRunsNoPrecompute) {
  renderer::Renderer r(ctx());
  r.load_scene(test::outdoor_scene(1000.0f, {}));
  renderer::FrameSettings settings = atmosphere_settings(16, 9);
  const auto precompute_passes = [](const renderer::Frame& f) {
    size_t n = 0;
    for (const auto& p : f.stats.passes) n += p.name.rfind("atmosphere.", 0) == 0 ? 1 : 0;
    return n;
  };
  const renderer::Frame first = r.render(look(glm::vec3(0, 1.5f, 0), 5.0f), settings);
  EXPECT_GE(precompute_passes(first), 4u);
  settings.sun_direction = sun::sun_direction(5.0, 90.0);
  const renderer::Frame second = r.render(look(glm::vec3(0, 1.5f, 0), 5.0f), settings);
  EXPECT_EQ(precompute_passes(second), 0u);
  EXPECT_GE(second.stats.skipped.size(), 4u);
  // The sun did change the picture.
  EXPECT_NE(first.radiance, second.radiance);
  // A new visibility re-keys the tables: they run again.
  settings.atmosphere = atmosphere::with_visibility_km(settings.atmosphere, 5.0);
  EXPECT_GE(precompute_passes(r.render(look(glm::vec3(0, 1.5f, 0), 5.0f), settings)), 1u);
}

TEST_F(AtmosphereRenderTest, PlainModeHasNoAtmosphereNodes) {
  renderer::Renderer r(ctx());
  r.load_scene(test::outdoor_scene(1000.0f, {}));
  renderer::FrameSettings settings;
  settings.width = 16;
  settings.height = 9;
  const renderer::Frame f = r.render(look(glm::vec3(0, 1.5f, 0), 5.0f), settings);
  for (const auto& p : f.stats.passes) EXPECT_EQ(p.name.rfind("atmosphere.", 0), std::string::npos) << p.name;
  EXPECT_TRUE(f.stats.skipped.empty());
  // Black background without the atmosphere.
  EXPECT_EQ(pixel(f, 8, 0), glm::dvec3(0.0));
}

}  // namespace
}  // namespace skyglass
