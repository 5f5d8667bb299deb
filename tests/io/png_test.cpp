#include "engine/io/io_error.hpp"
#include "engine/io/png.hpp"
#include "scratch_dir.hpp"

namespace {

using namespace skyglass::io;
using skyglass::io::test::ScratchDir;

TEST(Png, RoundTrip) {
  ScratchDir dir;
  const uint32_t w = 5, h = 3;
  std::vector<uint8_t> px(w * h * 4);
  for (std::size_t i = 0; i < px.size(); ++i) px[i] = static_cast<uint8_t>(i * 37);
  write_png(dir / "a.png", w, h, px);
  uint32_t rw = 0, rh = 0;
  EXPECT_EQ(read_png(dir / "a.png", rw, rh), px);
  EXPECT_EQ(rw, w);
  EXPECT_EQ(rh, h);
  EXPECT_EQ(dir.entries(), 1u);
}

TEST(Png, CreatesMissingDirectory) {
  ScratchDir dir;
  const std::vector<uint8_t> px(4, 200);
  write_png(dir / "x/y/a.png", 1, 1, px);
  uint32_t w = 0, h = 0;
  EXPECT_EQ(read_png(dir / "x/y/a.png", w, h), px);
}

TEST(Png, SizeMismatchIsRefused) {
  ScratchDir dir;
  const std::vector<uint8_t> px(15);
  EXPECT_THROW(write_png(dir / "a.png", 2, 2, px), IoError);
  EXPECT_EQ(dir.entries(), 0u);
}

TEST(Png, UnwritablePathNamesIt) {
  const std::vector<uint8_t> px(4);
  try {
    write_png("/proc/x.png", 1, 1, px);
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/x.png"), std::string::npos) << e.what();
  }
}

TEST(Png, ReadingGarbageNamesTheFile) {
  ScratchDir dir;
  std::ofstream(dir / "fake.png") << "not a png";
  uint32_t w = 0, h = 0;
  try {
    (void)read_png(dir / "fake.png", w, h);
    FAIL() << "no exception";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("fake.png"), std::string::npos) << e.what();
  }
}

}  // namespace
