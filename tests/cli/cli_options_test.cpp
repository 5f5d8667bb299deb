// Argument parsing: every rejection names the offending argument.
#include "tools/cli/cli_options.hpp"
#include "tools/cli/lut_knobs.hpp"

#include <gtest/gtest.h>

namespace skyglass::cli {
namespace {

std::string rejection(const std::vector<std::string>& args) {
  try {
    parse_options(args);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(CliOptions, ParsesAFullRenderCommand) {
  const Options o = parse_options({"render", "--scene", "a.glb", "--width", "640", "--height", "360", "--out",
                                   "o.exr", "--png", "o.png", "--camera", "2", "--timings", "--frames", "10"});
  EXPECT_EQ(o.command, "render");
  EXPECT_EQ(o.scene, "a.glb");
  EXPECT_EQ(o.width, 640u);
  EXPECT_EQ(o.height, 360u);
  EXPECT_EQ(o.out_exr, "o.exr");
  EXPECT_EQ(o.out_png, "o.png");
  ASSERT_TRUE(o.camera.has_value());
  EXPECT_EQ(*o.camera, 2u);
  EXPECT_TRUE(o.timings);
  EXPECT_EQ(o.frames, 10u);
  EXPECT_FALSE(o.camera_step.has_value());
}

TEST(CliOptions, CameraStepMovesTheCameraBetweenTimedFramesOnly) {
  const Options o = parse_options({"render", "--scene", "a.glb", "--out", "o.exr", "--timings", "--camera-step",
                                   "0.5,0,-1"});
  ASSERT_TRUE(o.camera_step.has_value());
  EXPECT_EQ(*o.camera_step, (std::array<float, 3>{0.5f, 0.0f, -1.0f}));
  EXPECT_NE(rejection({"render", "--scene", "a.glb", "--out", "o.exr", "--camera-step", "1,0,0"}).find("--timings"),
            std::string::npos);
}

TEST(CliOptions, LightingDrawsAreSplitOrSingle) {
  EXPECT_TRUE(parse_options({"render", "--scene", "a.glb", "--out", "o.exr"}).split_lighting);
  EXPECT_FALSE(
      parse_options({"render", "--scene", "a.glb", "--out", "o.exr", "--lighting-draws", "single"}).split_lighting);
  EXPECT_NE(rejection({"render", "--scene", "a.glb", "--out", "o.exr", "--lighting-draws", "both"}).find("--lighting-draws"),
            std::string::npos);
}

TEST(CliOptions, SkySkippingIsOnOrOff) {
  EXPECT_TRUE(parse_options({"render", "--scene", "a.glb", "--out", "o.exr"}).sky_skipping);
  EXPECT_FALSE(parse_options({"render", "--scene", "a.glb", "--out", "o.exr", "--sky-skipping", "off"}).sky_skipping);
  EXPECT_NE(rejection({"render", "--scene", "a.glb", "--out", "o.exr", "--sky-skipping", "maybe"}).find("--sky-skipping"),
            std::string::npos);
}

TEST(CliOptions, RejectsBadArgumentsWithTheirName) {
  EXPECT_NE(rejection({}).find("missing command"), std::string::npos);
  EXPECT_NE(rejection({"paint"}).find("'paint'"), std::string::npos);
  EXPECT_NE(rejection({"render", "--out", "x.exr"}).find("--scene"), std::string::npos);
  EXPECT_NE(rejection({"render", "--scene", "a.glb"}).find("--out"), std::string::npos);
  EXPECT_NE(rejection({"render", "--scene", "a.glb", "--out", "x.exr", "--width", "0"}).find("--width"),
            std::string::npos);
  EXPECT_NE(rejection({"render", "--scene", "a.glb", "--out", "x.exr", "--width", "12abc"}).find("12abc"),
            std::string::npos);
  EXPECT_NE(rejection({"render", "--scene", "a.glb", "--out", "x.exr", "--height", "99999"}).find("--height"),
            std::string::npos);
  EXPECT_NE(rejection({"render", "--scene", "a.glb", "--out", "x.png"}).find(".exr"), std::string::npos);
  EXPECT_NE(rejection({"render", "--scene", "a.glb", "--out", "x.exr", "--bogus"}).find("--bogus"), std::string::npos);
  EXPECT_NE(rejection({"render", "--scene"}).find("needs a value"), std::string::npos);
  EXPECT_NE(rejection({"graph", "--scene", "a.glb"}).find("--dot"), std::string::npos);
  EXPECT_NE(rejection({"render", "--scene", "a.glb", "--out", "x.exr", "--exposure", "bright"}).find("--exposure"),
            std::string::npos);
  EXPECT_NE(rejection({"render", "--scene", "a.glb", "--out", "x.exr", "--orders", "0"}).find("--orders"),
            std::string::npos);
  EXPECT_NE(rejection({"render", "--scene", "a.glb", "--out", "x.exr", "--eye", "1,2"}).find("--eye"),
            std::string::npos);
  EXPECT_NE(rejection({"render", "--scene", "a.glb", "--out", "x.exr", "--atmosphere", "maybe"}).find("maybe"),
            std::string::npos);
  EXPECT_NE(rejection({"render", "--scene", "a.glb", "--out", "x.exr", "--time", "2024-06-21T12:00Z"}).find("--lat"),
            std::string::npos);
  EXPECT_NE(rejection({"render", "--scene", "a.glb", "--out", "x.exr", "--sun-elevation", "95"}).find("--sun-elevation"),
            std::string::npos);
}

TEST(CliOptions, LutKnobsParseAndApplyOntoThePreset) {
  const Options o = parse_options({"luts", "--out", "dir", "--lut-preset", "fast", "--adaptive", "0.02", "--max-orders",
                                   "6", "--scattering-size", "16,64,16,4", "--density-directions", "4", "--lut-fp32"});
  EXPECT_EQ(o.luts_out, "dir");
  const atmosphere::LutSettings s = apply_lut_knobs(o, atmosphere::LutSettings{});
  const atmosphere::LutSettings fast = atmosphere::LutSettings::fast();
  EXPECT_TRUE(s.adaptive);
  EXPECT_DOUBLE_EQ(s.epsilon, 0.02);
  EXPECT_EQ(s.max_orders, 6u);
  EXPECT_TRUE(s.fp32_scattering);
  EXPECT_EQ(s.scattering, (atmosphere::ScatteringSize{16, 64, 16, 4}));
  EXPECT_EQ(s.density_directions, 4u);
  EXPECT_EQ(s.density, fast.density);  // untouched knobs keep the preset's values
  EXPECT_EQ(s.multiple_segments, fast.multiple_segments);
}

TEST(CliOptions, LutKnobRejectionsNameTheFlag) {
  EXPECT_NE(rejection({"luts"}).find("--out DIR"), std::string::npos);
  EXPECT_NE(rejection({"luts", "--out", "d", "--scattering-size", "8,16"}).find("R,MU,MU_S,NU"), std::string::npos);
  EXPECT_NE(rejection({"luts", "--out", "d", "--orders", "3", "--adaptive", "0.1"}).find("not both"),
            std::string::npos);
  EXPECT_NE(rejection({"luts", "--out", "d", "--max-orders", "3"}).find("--adaptive"), std::string::npos);
  EXPECT_NE(rejection({"luts", "--out", "d", "--lut-preset", "turbo"}).find("turbo"), std::string::npos);
  EXPECT_NE(rejection({"render", "--scene", "a.glb", "--out", "x.exr", "--adaptive", "0.1"}).find("--orders N"),
            std::string::npos);
}

TEST(CliOptions, SkyPathAndItsTableSizes) {
  EXPECT_EQ(parse_options({"render", "--scene", "a.glb", "--out", "x.exr"}).sky_path, "full");  // the default
  const Options o = parse_options({"render", "--scene", "a.glb", "--out", "x.exr", "--sky-path", "fast",
                                   "--sky-view-size", "96,54", "--froxels", "16,16,24"});
  EXPECT_EQ(o.sky_path, "fast");
  EXPECT_EQ(o.sky_view_size, (std::array<uint32_t, 2>{96, 54}));
  EXPECT_EQ(o.froxels, (std::array<uint32_t, 3>{16, 16, 24}));
  EXPECT_NE(rejection({"render", "--scene", "a.glb", "--out", "x.exr", "--sky-path", "quick"}).find("quick"),
            std::string::npos);
  EXPECT_NE(rejection({"render", "--scene", "a.glb", "--out", "x.exr", "--sky-view-size", "96,55"}).find("even"),
            std::string::npos);
  EXPECT_NE(rejection({"render", "--scene", "a.glb", "--out", "x.exr", "--froxels", "16,16"}).find("X,Y,Z"),
            std::string::npos);
}

}  // namespace
}  // namespace skyglass::cli
