// `skyglass luts` end to end, at small table sizes: every table lands as an EXR
// of the documented shape with finite, non-negative values, and the step times
// are printed; adaptive orders report the orders used.
#include "engine/io/exr.hpp"
#include "tests/cli/process_support.hpp"

#include <cmath>
#include <regex>

namespace fs = std::filesystem;

namespace skyglass::test {
namespace {

class LutsProcessTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = fresh_test_dir("skyglass-luts-"); }
  void TearDown() override { fs::remove_all(dir_); }
  ProcessResult luts(const std::string& knobs) {
    return run_process(SKYGLASS_EXECUTABLE, "luts --out " + (dir_ / "out").string() + " " + knobs, dir_ / "log.txt");
  }
  fs::path dir_;
};

// Small tables: 8 r x 16 mu x 8 mu_s x 4 nu, 4 x 8 density directions.
const std::string k_small = "--scattering-size 8,16,8,4 --density-directions 4";

TEST_F(LutsProcessTest, WritesEveryTableAsFiniteExrAndPrintsStepTimes) {
  const ProcessResult r = luts(k_small + " --orders 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  struct Expected {
    const char* name;
    uint32_t width, height;
  };
  // 3D tables stack their r slices vertically: (nu * mu_s) x (mu * r).
  for (const Expected& e : {Expected{"transmittance", 256, 64}, Expected{"scattering", 32, 128},
                            Expected{"single_mie", 32, 128}, Expected{"irradiance", 64, 16}}) {
    const fs::path path = dir_ / "out" / (std::string(e.name) + ".exr");
    ASSERT_TRUE(fs::exists(path)) << path;
    const io::ExrImage image = io::read_exr(path);
    EXPECT_EQ(image.width, e.width) << e.name;
    EXPECT_EQ(image.height, e.height) << e.name;
    size_t bad = 0, positive = 0;
    for (float v : image.rgba) {
      bad += !(std::isfinite(v) && v >= 0.0f);
      positive += v > 0.0f;
    }
    EXPECT_EQ(bad, 0u) << e.name;
    EXPECT_GT(positive, image.rgba.size() / 4) << e.name;  // alpha alone is a quarter
    const auto attributes = io::read_exr_attributes(path);
    EXPECT_TRUE(attributes.count("skyglassLutLayout")) << e.name;
    EXPECT_TRUE(attributes.count("skyglassLutUnits")) << e.name;
  }
  for (const char* step : {"atmosphere.transmittance", "atmosphere.direct_irradiance", "atmosphere.single_scattering",
                           "atmosphere.scattering_density.2", "atmosphere.indirect_irradiance.2",
                           "atmosphere.multiple_scattering.2", "total"}) {
    const std::regex line(std::string("\\n\\s*") + step + "\\s+[0-9]+\\.[0-9]");
    EXPECT_TRUE(std::regex_search(r.output, line)) << step << " has no time in:\n" << r.output;
  }
  EXPECT_NE(r.output.find("MiB"), std::string::npos) << r.output;
}

TEST_F(LutsProcessTest, AdaptiveOrdersReportTheOrdersUsed) {
  const ProcessResult r = luts(k_small + " --adaptive 1 --max-orders 3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("orders used: ([0-9]+) \\(adaptive\\)"))) << r.output;
  const int used = std::stoi(m[1]);
  EXPECT_GE(used, 2);
  EXPECT_LE(used, 3);
  EXPECT_NE(r.output.find("order 2: largest relative contribution"), std::string::npos) << r.output;
}

TEST_F(LutsProcessTest, BadKnobsExitWithUsageAndWriteNothing) {
  const ProcessResult r = luts("--scattering-size 8,15,8");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--scattering-size"), std::string::npos) << r.output;
  const ProcessResult odd = luts("--scattering-size 8,15,8,4");  // mu must be even
  EXPECT_EQ(odd.exit_code, 1) << odd.output;
  EXPECT_NE(odd.output.find("scattering.mu"), std::string::npos) << odd.output;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "scattering.exr"));
}

}  // namespace
}  // namespace skyglass::test
