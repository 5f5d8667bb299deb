// The frame-shape rules: when the sky classification runs (the one rule shared by
// rendering and `skyglass graph --dot`), the render size under a lens warp, and
// the spectral-to-photometric channel scale.
#include "engine/renderer/frame_shape.hpp"

#include "engine/atmosphere/gpu_uniforms.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace skyglass::renderer {
namespace {

FrameSettings fast_sky_settings(uint32_t width, uint32_t height) {
  FrameSettings s;
  s.width = width;
  s.height = height;
  s.lighting = LightingMode::Atmosphere;
  s.sky_path = SkyPath::Fast;
  return s;
}

constexpr SkyClassificationFacts k_first_frame{true, false, true};

TEST(FrameShapeSky, AFirstFastFrameOnADeviceThatCanSkipClassifies) {
  EXPECT_TRUE(classify_sky(fast_sky_settings(640, 360), true, k_first_frame));
}

TEST(FrameShapeSky, EachMissingConditionTurnsTheClassificationOff) {
  const FrameSettings s = fast_sky_settings(640, 360);
  EXPECT_FALSE(classify_sky(s, false, k_first_frame)) << "full sky path";
  FrameSettings forced = s;
  forced.skip_hidden_sky = false;
  EXPECT_FALSE(classify_sky(forced, true, k_first_frame)) << "skipping switched off";
  EXPECT_FALSE(classify_sky(s, true, {false, false, true})) << "no conditional rendering";
  EXPECT_FALSE(classify_sky(s, true, {true, true, true})) << "the last frame showed sky";
  EXPECT_FALSE(classify_sky(s, true, {true, false, false})) << "the table would be skipped anyway";
}

TEST(FrameShapeSky, TheProofIsTriedOnlyWhileItCostsLessThanTheTable) {
  // Default table 192 x 108 at 64 pixels per texel: up to 1,327,104 pixels.
  EXPECT_TRUE(classify_sky(fast_sky_settings(1280, 720), true, k_first_frame));
  EXPECT_FALSE(classify_sky(fast_sky_settings(1920, 1080), true, k_first_frame));
  FrameSettings cheap = fast_sky_settings(1920, 1080);
  cheap.fast_sky.sky_skip_pixels_per_texel = 128;
  EXPECT_TRUE(classify_sky(cheap, true, k_first_frame));
}

TEST(FrameShapeSky, ALensWarpCountsThePixelsOfItsSourceView) {
  FrameSettings s = fast_sky_settings(640, 360);
  s.lens_warp = FrameSettings::LensWarp{1920, 1080, std::make_shared<const std::vector<glm::vec2>>()};
  EXPECT_EQ(render_size(s), glm::uvec2(1920, 1080));
  EXPECT_FALSE(classify_sky(s, true, k_first_frame));
}

TEST(FrameShape, TheFastPathAndItsClassificationNeedTheAtmosphere) {
  FrameSettings plain = fast_sky_settings(640, 360);
  plain.lighting = LightingMode::Plain;
  const FrameShape shape = frame_shape(plain, true, k_first_frame, false);
  EXPECT_FALSE(shape.fast_sky);
  EXPECT_FALSE(shape.classify_sky);
  const FrameShape atmosphere = frame_shape(fast_sky_settings(640, 360), true, k_first_frame, true, 11, 12);
  EXPECT_TRUE(atmosphere.fast_sky);
  EXPECT_TRUE(atmosphere.classify_sky);
  EXPECT_TRUE(atmosphere.transparency);
  EXPECT_EQ(atmosphere.sky_view_key, 11u);
  EXPECT_EQ(atmosphere.aerial_perspective_key, 12u);
  EXPECT_EQ(atmosphere.render_size, glm::uvec2(640, 360));
  EXPECT_EQ(atmosphere.output_size, glm::uvec2(640, 360));
}

TEST(FrameShape, TheChannelScaleTurnsTheSunIntoGreyOfItsLuminance) {
  FrameSettings plain;
  EXPECT_EQ(channel_scale(plain), glm::vec3(1.0f));
  const FrameSettings s = fast_sky_settings(64, 64);
  const glm::vec3 scale = channel_scale(s);
  const atmosphere::Rgb& e = s.atmosphere.solar_irradiance;
  const atmosphere::Rgb k = atmosphere::radiance_to_luminance();
  const double luminance = e[0] * k[0] + e[1] * k[1] + e[2] * k[2];
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(double(scale[c]) * e[c], luminance, 1e-4 * luminance) << "channel " << c;
  EXPECT_EQ(frame_shape(s, false, SkyClassificationFacts{}, false).exposure.channel_scale, scale);
}

}  // namespace
}  // namespace skyglass::renderer
