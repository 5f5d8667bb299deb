// Argument parsing: every rejection names the offending argument.
#include "tools/cli/cli_options.hpp"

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

}  // namespace
}  // namespace skyglass::cli
