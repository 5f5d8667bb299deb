// Argument parsing: every rejection names the offending argument.
#include "tools/cli/cli_options.hpp"
#include "engine/api/frame_request.hpp"
#include "tools/cli/engine_request.hpp"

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

// Every registered technique knob is a flag of its own name; values are checked
// against the knob's spec, and the knobs given (only those) reach EngineOptions.
TEST(CliOptions, TechniqueKnobsAreFlagsCheckedAgainstTheirSpec) {
  const std::vector<std::string> base = {"render", "--scene", "a.glb", "--out", "o.exr"};
  const auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  EXPECT_TRUE(parse_options(base).transparency_knobs.empty());
  const Options o = parse_options(with({"--list-depth", "32", "--inferred-lighting-scale", "2", "--list-rounds", "7"}));
  EXPECT_EQ(o.transparency_knobs,
            (std::map<std::string, double>{{"inferred-lighting-scale", 2}, {"list-depth", 32}, {"list-rounds", 7}}));
  EXPECT_EQ(engine_options(o).transparency_knobs, o.transparency_knobs);
  EXPECT_NE(rejection(with({"--list-depth", "12"})).find("--list-depth expects 8, 16 or 32, got 12"), std::string::npos)
      << rejection(with({"--list-depth", "12"}));
  EXPECT_NE(rejection(with({"--inferred-lighting-scale", "3"})).find("1, 2 or 4"), std::string::npos);
  EXPECT_NE(rejection(with({"--list-rounds", "1.5"})).find("whole number"), std::string::npos);
  EXPECT_NE(rejection(with({"--list-rounds", "0"})).find("--list-rounds"), std::string::npos);
  EXPECT_NE(rejection(with({"--list-depthx", "8"})).find("unknown option '--list-depthx'"), std::string::npos);
  for (const TransparencyKnob& k : transparency_knobs())
    EXPECT_NE(usage().find("--" + k.name + " V"), std::string::npos) << k.name << " missing from the usage text";
}

TEST(CliOptions, ShadowFlagsReachTheEngineOptionsAndBadValuesNameTheFlag) {
  const std::vector<std::string> base = {"render", "--scene", "a.glb", "--out", "o.exr"};
  const auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  EXPECT_FALSE(engine_options(parse_options(base)).shadows.enabled);
  const EngineOptions e =
      engine_options(parse_options(with({"--shadows", "on", "--shadow-cascades", "3", "--shadow-resolution", "1024",
                                         "--shadow-filter", "pcf", "--shadow-distance", "80"})));
  EXPECT_TRUE(e.shadows.enabled);
  EXPECT_EQ(e.shadows.cascades, 3u);
  EXPECT_EQ(e.shadows.resolution, 1024u);
  EXPECT_EQ(e.shadows.filter, ShadowFilter::Pcf);
  EXPECT_DOUBLE_EQ(e.shadows.max_distance_m, 80.0);
  EXPECT_NE(rejection(with({"--shadows", "maybe"})).find("--shadows"), std::string::npos);
  EXPECT_NE(rejection(with({"--shadow-cascades", "5"})).find("--shadow-cascades"), std::string::npos);
  EXPECT_NE(rejection(with({"--shadow-resolution", "100"})).find("--shadow-resolution"), std::string::npos);
  EXPECT_NE(rejection(with({"--shadow-filter", "soft"})).find("hard, pcf or pcss"), std::string::npos);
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

TEST(CliOptions, LutKnobsReachTheEngineAndRefineThePreset) {
  const Options o = parse_options({"luts", "--out", "dir", "--lut-preset", "fast", "--adaptive", "0.02", "--max-orders",
                                   "6", "--scattering-size", "16,64,16,4", "--density-directions", "4", "--lut-fp32"});
  EXPECT_EQ(o.luts_out, "dir");
  const EngineOptions e = engine_options(o);
  EXPECT_TRUE(e.atmosphere.fast_luts);
  const atmosphere::LutSettings s = api::lut_settings_of(e.atmosphere.fast_luts, e.atmosphere.luts);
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

namespace skyglass::cli {
namespace {

std::vector<SceneView> some_views() {
  std::vector<SceneView> v(4);
  v[0].name = "street";
  v[1].name = "square";
  v[2].name = "dashcam";
  v[2].source = SceneView::Source::GltfCamera;
  v[3].name = "mirror";
  v[3].source = SceneView::Source::GltfCamera;
  v[3].vertical_fov_rad = 0.3;
  return v;
}

TEST(CliEngineRequest, PicksTheViewTheCommandLineNames) {
  const std::vector<SceneView> views = some_views();
  EXPECT_EQ(pick_view(views, parse_options({"render", "--scene", "a.json", "--out", "x.exr"})).name, "street");
  EXPECT_EQ(pick_view(views, parse_options({"render", "--scene", "a.json", "--out", "x.exr", "--view", "square"})).name,
            "square");
  EXPECT_EQ(pick_view(views, parse_options({"render", "--scene", "a.glb", "--out", "x.exr", "--camera", "1"})).name,
            "mirror");
  try {
    pick_view(views, parse_options({"render", "--scene", "a.json", "--out", "x.exr", "--view", "roof"}));
    ADD_FAILURE() << "an unknown view was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("street, square"), std::string::npos) << e.what();
  }
  EXPECT_THROW(pick_view(views, parse_options({"render", "--scene", "a.glb", "--out", "x.exr", "--camera", "2"})),
               std::runtime_error);
  const SceneView eye = pick_view(views, parse_options({"render", "--scene", "a.glb", "--out", "x.exr", "--eye",
                                                        "0,10,0", "--look-at", "0,0,0", "--fov", "90"}));
  EXPECT_NEAR(eye.vertical_fov_rad, 1.5707963, 1e-6);
  EXPECT_DOUBLE_EQ(eye.pose.position[1], 10.0);  // straight down is allowed: the up vector rolls
}

TEST(CliEngineRequest, LeavesUnsetWhatTheCommandLineDoesNotGive) {
  const SceneView view = some_views()[3];
  const FrameRequest plain = frame_request(parse_options({"render", "--scene", "a.glb", "--out", "x.exr"}), view);
  EXPECT_FALSE(plain.sun_direction || plain.solar_time || plain.visibility_km || plain.exposure.mode);
  EXPECT_DOUBLE_EQ(plain.vertical_fov_rad, 0.3);
  EXPECT_FALSE(plain.outputs.tonemapped_rgba8);
  const FrameRequest given =
      frame_request(parse_options({"render", "--scene", "a.glb", "--out", "x.exr", "--png", "x.png", "--sun-elevation",
                                   "10", "--sun-azimuth", "90", "--exposure", "12", "--visibility-km", "5"}),
                    view);
  ASSERT_TRUE(given.sun_direction);
  EXPECT_GT((*given.sun_direction)[0], 0.9);  // azimuth 90: east, +X
  EXPECT_EQ(given.exposure.mode, ExposureMode::Ev100);
  EXPECT_DOUBLE_EQ(given.exposure.value, 12.0);
  EXPECT_DOUBLE_EQ(*given.visibility_km, 5.0);
  EXPECT_TRUE(given.outputs.tonemapped_rgba8);
  const FrameRequest timed = frame_request(parse_options({"render", "--scene", "a.glb", "--out", "x.exr", "--time",
                                                          "2024-06-21T12:00Z", "--lat", "48", "--lon", "11"}),
                                           view);
  ASSERT_TRUE(timed.solar_time);
  EXPECT_EQ(timed.solar_time->iso8601, "2024-06-21T12:00Z");
}

}  // namespace
}  // namespace skyglass::cli
