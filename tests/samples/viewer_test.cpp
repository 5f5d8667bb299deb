// The viewer's CPU parts: argument checking, the fly camera and the sun control.
#include "samples/viewer/fly_camera.hpp"
#include "samples/viewer/viewer_options.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace skyglass::viewer {
namespace {

ViewerOptions parse(const std::vector<std::string>& args) {
  return parse_viewer_options(args, "wboit", "scene.json");
}

TEST(ViewerOptions, DefaultsOpenAWindowOnTheDefaultScene) {
  const ViewerOptions o = parse({});
  EXPECT_EQ(o.technique, "wboit");
  EXPECT_EQ(o.scene, "scene.json");
  EXPECT_FALSE(o.headless());
  EXPECT_EQ(o.frames, 0u);
}

TEST(ViewerOptions, OutWithoutWindowIsHeadlessAndWindowKeepsTheWindow) {
  EXPECT_TRUE(parse({"--frames", "3", "--out", "d"}).headless());
  EXPECT_FALSE(parse({"--frames", "3", "--out", "d", "--window"}).headless());
  const ViewerOptions o = parse({"--window", "--out", "d", "--resize", "256x144"});
  EXPECT_EQ(o.resize_width, 256u);
  EXPECT_EQ(o.resize_height, 144u);
}

TEST(ViewerOptions, RejectionsNameTheArgument) {
  const auto message = [](const std::vector<std::string>& args) {
    try {
      parse(args);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message({"--out", "d"}).find("--frames"), std::string::npos);  // headless needs a length
  EXPECT_NE(message({"--frames", "0"}).find("--frames"), std::string::npos);
  EXPECT_NE(message({"--width", "12x"}).find("--width"), std::string::npos);
  EXPECT_NE(message({"--atmosphere", "maybe"}).find("--atmosphere"), std::string::npos);
  EXPECT_NE(message({"--resize", "640"}).find("--resize"), std::string::npos);
  EXPECT_NE(message({"--frames", "2", "--out", "d", "--resize", "64x64"}).find("--resize"), std::string::npos);
  EXPECT_NE(message({"--exr"}).find("--exr"), std::string::npos);
  EXPECT_NE(message({"--scene"}).find("--scene needs a value"), std::string::npos);
  EXPECT_NE(message({"--bogus"}).find("'--bogus'"), std::string::npos);
}

TEST(FlyCamera, KeepsTheViewItWasGiven) {
  SceneView v;
  v.name = "corner";
  v.vertical_fov_rad = 0.7;
  v.pose = CameraPose::look_at({14, 4, 18}, {0, 1, 3});
  FlyCamera fly;
  fly.set(v);
  const SceneView back = fly.view();
  EXPECT_EQ(back.name, "corner");
  EXPECT_DOUBLE_EQ(back.vertical_fov_rad, 0.7);
  for (size_t i = 0; i < 3; ++i) EXPECT_NEAR(back.pose.position[i], v.pose.position[i], 1e-5) << i;
  // The same rotation, up to the quaternion's sign.
  double dot = 0.0;
  for (size_t i = 0; i < 4; ++i) dot += back.pose.orientation[i] * v.pose.orientation[i];
  EXPECT_NEAR(std::abs(dot), 1.0, 1e-5);
}

TEST(FlyCamera, MovesAlongTheViewAndTurnsWithTheMouse) {
  SceneView v;
  v.pose = CameraPose::look_at({0, 1, 0}, {0, 1, -1});  // looks -Z
  FlyCamera fly;
  fly.set(v);
  fly.move(glm::vec3(0, 0, 1), 2.0, 1.5);  // forward for 2 s at 1.5 m/s
  EXPECT_NEAR(fly.position().z, -3.0f, 1e-5f);
  fly.move(glm::vec3(1, 0, 0), 1.0, 1.0);  // right = +X when looking down -Z
  EXPECT_NEAR(fly.position().x, 1.0f, 1e-5f);
  fly.look(100.0, 0.0);  // mouse right: turn right (towards +X)
  EXPECT_GT(fly.forward().x, 0.1f);
  fly.look(0.0, 1e6);  // far down: pitch stops short of straight down
  EXPECT_GT(fly.forward().y, -1.0f);
  EXPECT_LT(fly.forward().y, -0.99f);
}

TEST(SunControl, RoundTripsTheSolarConventionAndClampsElevation) {
  SunControl sun;
  sun.set(sun_direction(30.0, 250.0));
  EXPECT_NEAR(sun.elevation_deg(), 30.0, 1e-3);
  EXPECT_NEAR(sun.azimuth_deg(), 250.0, 1e-3);
  sun.move(45.0, 20.0, 10.0);  // +450 deg azimuth, +200 deg elevation
  EXPECT_NEAR(sun.azimuth_deg(), 340.0, 1e-3);
  EXPECT_DOUBLE_EQ(sun.elevation_deg(), 90.0);
  sun.move(0.0, -20.0, 100.0);
  EXPECT_DOUBLE_EQ(sun.elevation_deg(), -20.0);
}

}  // namespace
}  // namespace skyglass::viewer
