// Runs the real `skyglass` binary: bad inputs give one message and a non-zero
// exit and leave no output file; a good scene writes a valid EXR and PNG; the
// graph command writes DOT that Graphviz accepts.
#include "engine/io/atomic_write.hpp"
#include "engine/io/exr.hpp"
#include "engine/io/io_error.hpp"
#include "engine/io/png.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <sstream>

namespace fs = std::filesystem;

namespace {

struct Result {
  int exit_code;
  std::string output;  ///< stdout + stderr
};

class CliProcessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("skyglass-cli-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  Result run(const std::string& args) {
    const fs::path log = dir_ / "log.txt";
    const std::string cmd = std::string(SKYGLASS_EXECUTABLE) + " " + args + " > " + log.string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    std::ifstream f(log);
    std::stringstream ss;
    ss << f.rdbuf();
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
  }

  // Every file in the test directory except the log: a failed run must leave none.
  std::vector<fs::path> outputs() const {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir_))
      if (e.path().filename() != "log.txt" && e.path().filename() != "input.glb" && e.path().filename() != "input.gltf")
        files.push_back(e.path());
    return files;
  }

  std::string render_args(const fs::path& scene) const {
    // Plain lighting: these tests are about the executable, not the atmosphere precompute.
    return "render --atmosphere off --scene " + scene.string() + " --width 64 --height 48 --out " +
           (dir_ / "out.exr").string() + " --png " + (dir_ / "out.png").string();
  }

  fs::path dir_;
};

TEST_F(CliProcessTest, MissingFileFailsWithItsPathAndWritesNothing) {
  const Result r = run(render_args(dir_ / "does-not-exist.glb"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("does-not-exist.glb"), std::string::npos) << r.output;
  EXPECT_TRUE(outputs().empty());
}

TEST_F(CliProcessTest, TruncatedGlbFailsAndWritesNothing) {
  std::ifstream src(std::string(SKYGLASS_ASSET_DIR) + "/gltf/Box/glTF-Binary/Box.glb", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(src)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 200u);
  std::ofstream(dir_ / "input.glb", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const Result r = run(render_args(dir_ / "input.glb"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("error"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("Segmentation"), std::string::npos);
  EXPECT_TRUE(outputs().empty());
}

TEST_F(CliProcessTest, NonGltfFileFailsAndWritesNothing) {
  std::ofstream(dir_ / "input.gltf") << "this is not json, let alone glTF\n";
  const Result r = run(render_args(dir_ / "input.gltf"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("input.gltf"), std::string::npos) << r.output;
  EXPECT_TRUE(outputs().empty());
}

TEST_F(CliProcessTest, BadArgumentExitsWithUsage) {
  const Result r = run("render --scene x.glb --width banana --out o.exr");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("banana"), std::string::npos);
  EXPECT_NE(r.output.find("usage"), std::string::npos);
}

TEST_F(CliProcessTest, RendersBoxToExrAndPng) {
  const Result r = run(render_args(fs::path(SKYGLASS_ASSET_DIR) / "gltf/Box/glTF-Binary/Box.glb"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto exr = skyglass::io::read_exr(dir_ / "out.exr");
  EXPECT_EQ(exr.width, 64u);
  EXPECT_EQ(exr.height, 48u);
  ASSERT_EQ(exr.z.size(), 64u * 48u);
  size_t finite = 0;
  for (float z : exr.z) finite += std::isfinite(z) ? 1 : 0;
  EXPECT_GT(finite, 64u * 48u / 10);  // the auto-framed box is visible
  const auto attributes = skyglass::io::read_exr_attributes(dir_ / "out.exr");
  ASSERT_TRUE(attributes.count("skyglassRadianceUnits"));
  EXPECT_EQ(attributes.at("skyglassRadianceUnits"), "relative");
  uint32_t w = 0, h = 0;
  const auto png = skyglass::io::read_png(dir_ / "out.png", w, h);
  EXPECT_EQ(w, 64u);
  EXPECT_EQ(png.size(), 64u * 48u * 4u);
  // No temporary files are left behind next to the outputs.
  EXPECT_EQ(outputs().size(), 2u);
}

TEST_F(CliProcessTest, GraphCommandWritesDotThatGraphvizAccepts) {
  const fs::path dot = dir_ / "frame.dot";
  const Result r = run("graph --scene " + (fs::path(SKYGLASS_ASSET_DIR) / "gltf/Box/glTF-Binary/Box.glb").string() +
                       " --dot " + dot.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(dot));
  if (std::system("command -v dot > /dev/null 2>&1") != 0) GTEST_SKIP() << "graphviz not installed";
  const std::string cmd = "dot -Tsvg " + dot.string() + " -o " + (dir_ / "frame.svg").string();
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_GT(fs::file_size(dir_ / "frame.svg"), 500u);
}

TEST_F(CliProcessTest, SkyCommandWritesOneRowPerQuery) {
  std::ofstream(dir_ / "q.csv") << "altitude_m,view_zenith_deg,sun_zenith_deg,view_sun_azimuth_deg\n"
                                   "1.5,0,30,0\n1.5,95,30,0\n1000000,90,30,0\n";
  const Result r = run("sky --orders 1 --in " + (dir_ / "q.csv").string() + " --out " + (dir_ / "r.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream f(dir_ / "r.csv");
  std::string header, line;
  std::getline(f, header);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 16);
  std::vector<std::vector<double>> rows;
  while (std::getline(f, line)) {
    std::vector<double> values;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) values.push_back(std::stod(cell));
    ASSERT_EQ(values.size(), 17u) << line;
    for (double v : values) EXPECT_TRUE(std::isfinite(v)) << line;
    rows.push_back(values);
  }
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_GT(rows[0][5], 0.0);    // the zenith sky is lit
  EXPECT_EQ(rows[1][9], 0.0);    // a ray into the ground has no transmittance to the top
  EXPECT_EQ(rows[2][4], 0.0);    // from 1000 km, a horizontal ray misses the atmosphere
  EXPECT_EQ(rows[2][8], 1.0);
}

TEST_F(CliProcessTest, SkyCommandRejectsABadRowAndWritesNothing) {
  std::ofstream(dir_ / "q.csv") << "1.5,0,30,0\n1.5,zero,30\n";
  const Result r = run("sky --in " + (dir_ / "q.csv").string() + " --out " + (dir_ / "r.csv").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("q.csv:2"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "r.csv"));
}

}  // namespace
