// Golden images of the atmospheric lighting: a fixed synthetic street-like
// scene (ground, a near and a far wall) at three sun positions, rendered at
// 160x90 with small LUTs and compared with EXRs kept under tests/golden/.
// Metric: RMSE of the spectral radiance over all pixels divided by the mean
// radiance of the golden image (scale-free), tolerance 1 %; plus no pixel may
// differ by more than 10 % of the image's maximum. Regenerate after an
// intended change with SKYGLASS_UPDATE_GOLDEN=1 (and say why in the commit).
#include "engine/io/exr.hpp"
#include "engine/renderer/renderer.hpp"
#include "engine/scene/view.hpp"
#include "engine/sun/solar_position.hpp"
#include "outdoor_scene.hpp"
#include "tests/support/small_lut_settings.hpp"
#include "tests/support/vulkan_test.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

namespace skyglass {
namespace {

constexpr uint32_t k_width = 160, k_height = 90;

renderer::Frame render_golden_view(core::Context& ctx, float sun_elevation) {
  renderer::Renderer r(ctx);
  r.load_scene(test::outdoor_scene(5000.0f, {{40.0f, 6.0f, 8.0f, glm::vec3(0.7f, 0.35f, 0.2f)},
                                             {2000.0f, 400.0f, 150.0f, glm::vec3(0.3f, 0.5f, 0.3f)}}));
  renderer::FrameSettings s;
  s.width = k_width;
  s.height = k_height;
  s.lighting = renderer::LightingMode::Atmosphere;
  s.luts = test::small_lut_settings(2);
  s.exposure_mode = skyglass::ExposureMode::Ev100;
  s.exposure = 12.0f;
  s.sun_direction = sun::sun_direction(sun_elevation, 330.0);
  scene::Camera cam;
  const glm::vec3 eye(3.0f, 1.5f, 0.0f);
  cam.world = glm::inverse(glm::lookAt(eye, glm::vec3(0.0f, 3.0f, -40.0f), glm::vec3(0, 1, 0)));
  cam.yfov = glm::radians(55.0f);
  cam.znear = 0.05f;
  return r.render(scene::camera_view(cam, float(k_width) / float(k_height)), s);
}

class GoldenImageTest : public test::VulkanTest, public ::testing::WithParamInterface<float> {};

TEST_P(GoldenImageTest, MatchesTheKeptImage) {
  const float sun = GetParam();
  const renderer::Frame f = render_golden_view(ctx(), sun);
  const std::filesystem::path golden = std::filesystem::path(SKYGLASS_GOLDEN_DIR) /
                                       ("atmosphere_sun_" + std::to_string(int(std::lround(sun))) + "deg.exr");
  if (std::getenv("SKYGLASS_UPDATE_GOLDEN") != nullptr) {
    io::write_exr(golden, f.width, f.height, f.radiance, f.distance, {{"skyglassRadianceUnits", f.radiance_units}});
    GTEST_SKIP() << "wrote " << golden;
  }
  ASSERT_TRUE(std::filesystem::exists(golden)) << golden << " is missing: run with SKYGLASS_UPDATE_GOLDEN=1";
  const io::ExrImage g = io::read_exr(golden);
  ASSERT_EQ(g.width, f.width);
  ASSERT_EQ(g.height, f.height);
  double sum_sq = 0, sum = 0, max_value = 0, max_diff = 0;
  for (size_t i = 0; i < g.rgba.size(); ++i) {
    if (i % 4 == 3) continue;
    const double d = double(f.radiance[i]) - g.rgba[i];
    sum_sq += d * d;
    sum += g.rgba[i];
    max_value = std::max(max_value, double(g.rgba[i]));
    max_diff = std::max(max_diff, std::abs(d));
  }
  const double n = double(g.rgba.size()) * 0.75;
  const double relative_rmse = std::sqrt(sum_sq / n) / (sum / n);
  std::printf("golden sun %.0f deg: relative RMSE %.2e, max |diff| / max %.2e\n", sun, relative_rmse,
              max_diff / max_value);
  EXPECT_LT(relative_rmse, 0.01);
  EXPECT_LT(max_diff, 0.10 * max_value);
}

INSTANTIATE_TEST_SUITE_P(SunPositions, GoldenImageTest, ::testing::Values(30.0f, 2.0f, -4.0f));

}  // namespace
}  // namespace skyglass
