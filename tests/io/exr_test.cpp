#include "engine/io/exr.hpp"
#include "engine/io/io_error.hpp"
#include "scratch_dir.hpp"

#include <cmath>
#include <limits>

namespace {

using namespace skyglass::io;
using skyglass::io::test::ScratchDir;

TEST(Exr, RoundTripKeepsFloatValuesExactly) {
  ScratchDir dir;
  const uint32_t w = 7, h = 5;  // odd sizes catch stride mistakes
  std::vector<float> rgba(w * h * 4), z(w * h);
  for (uint32_t i = 0; i < w * h; ++i) {
    rgba[i * 4 + 0] = 0.001f * static_cast<float>(i);
    rgba[i * 4 + 1] = 1e4f;  // HDR: far outside half's precision
    rgba[i * 4 + 2] = 1.0f / 3.0f;
    rgba[i * 4 + 3] = i % 2 ? 1.0f : 0.25f;
    z[i] = 0.1f + 123.456f * static_cast<float>(i);
  }
  z[3] = std::numeric_limits<float>::infinity();  // sky: no hit
  const auto path = dir / "frame.exr";
  write_exr(path, w, h, rgba, z);
  const ExrImage img = read_exr(path);
  EXPECT_EQ(img.width, w);
  EXPECT_EQ(img.height, h);
  EXPECT_EQ(img.rgba, rgba);  // bit-exact: FLOAT channels, lossless ZIP
  EXPECT_EQ(img.z, z);
  EXPECT_EQ(dir.entries(), 1u);
}

TEST(Exr, StringAttributesRoundTrip) {
  ScratchDir dir;
  const std::vector<float> rgba = {1, 2, 3, 4};
  write_exr(dir / "a.exr", 1, 1, rgba, {}, {{"radianceUnits", "W m^-2 sr^-1 nm^-1"}, {"zUnits", "m"}});
  const auto attributes = read_exr_attributes(dir / "a.exr");
  ASSERT_TRUE(attributes.count("radianceUnits"));
  EXPECT_EQ(attributes.at("radianceUnits"), "W m^-2 sr^-1 nm^-1");
  EXPECT_EQ(attributes.at("zUnits"), "m");
}

TEST(Exr, WithoutDepthHasNoZ) {
  ScratchDir dir;
  const std::vector<float> rgba = {1, 2, 3, 4};
  write_exr(dir / "a.exr", 1, 1, rgba, {});
  const ExrImage img = read_exr(dir / "a.exr");
  EXPECT_EQ(img.rgba, rgba);
  EXPECT_TRUE(img.z.empty());
}

TEST(Exr, CreatesMissingDirectory) {
  ScratchDir dir;
  const std::vector<float> rgba(16, 0.5f);
  write_exr(dir / "new/dir/frame.exr", 2, 2, rgba, {});
  EXPECT_EQ(read_exr(dir / "new/dir/frame.exr").rgba, rgba);
}

TEST(Exr, SizeMismatchIsRefusedAndWritesNothing) {
  ScratchDir dir;
  const std::vector<float> rgba(15);
  EXPECT_THROW(write_exr(dir / "bad.exr", 2, 2, rgba, {}), IoError);
  const std::vector<float> ok(16), z(3);
  EXPECT_THROW(write_exr(dir / "bad.exr", 2, 2, ok, z), IoError);
  EXPECT_THROW(write_exr(dir / "bad.exr", 0, 2, {}, {}), IoError);
  EXPECT_EQ(dir.entries(), 0u);
}

TEST(Exr, UnwritablePathNamesIt) {
  const std::vector<float> rgba(4);
  try {
    write_exr("/proc/x.exr", 1, 1, rgba, {});
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/x.exr"), std::string::npos) << e.what();
  }
}

TEST(Exr, ReadingGarbageNamesTheFile) {
  ScratchDir dir;
  std::ofstream(dir / "fake.exr") << "not an exr";
  try {
    (void)read_exr(dir / "fake.exr");
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("fake.exr"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)read_exr(dir / "missing.exr"), IoError);
}

}  // namespace
