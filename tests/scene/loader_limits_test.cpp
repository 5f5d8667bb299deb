// Loader limits (docs/loader-limits.md): absurd sizes and counts get a
// SceneError that says what is wrong before anything large is allocated.
// Inputs found by the fuzz targets (tests/fuzz) are kept in fuzz_regressions/
// and replayed here in the normal and sanitizer builds.
#include "test_support.hpp"

#include "engine/scene/scene_file_desc.hpp"

#include <fstream>
#include <iterator>

namespace {

using namespace skyglass::scene;
using namespace skyglass::scene::test;

const std::filesystem::path k_fuzz_regressions = SKYGLASS_FUZZ_REGRESSION_DIR;

void put_be32(std::vector<uint8_t>& out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<uint8_t>(v >> s));
}

// A PNG's signature and IHDR chunk (stb_image does not check CRCs).
std::vector<uint8_t> png_header(uint32_t width, uint32_t height) {
  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  put_be32(png, 13);
  png.insert(png.end(), {'I', 'H', 'D', 'R'});
  put_be32(png, width);
  put_be32(png, height);
  png.insert(png.end(), {8, 6, 0, 0, 0});  // 8-bit RGBA, no interlace
  put_be32(png, 0);                         // CRC
  return png;
}

void add_chunk(std::vector<uint8_t>& png, const char* type, uint32_t declared_length,
               const std::vector<uint8_t>& data) {
  put_be32(png, declared_length);
  png.insert(png.end(), type, type + 4);
  png.insert(png.end(), data.begin(), data.end());
  put_be32(png, 0);
}

std::filesystem::path with_png(const ScratchDir& dir, const std::vector<uint8_t>& png) {
  GltfBuilder b = triangle();
  b.doc["images"] = {{{"uri", "data:image/png;base64," + base64(png)}}};
  return b.write(dir / "image.gltf");
}

// Each input as its fuzz target ran it; anything but success or SceneError
// (another exception, a sanitizer report) fails the test.
TEST(LoaderLimits, GltfFuzzRegressionsLoadOrThrowSceneError) {
  std::size_t replayed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(k_fuzz_regressions / "gltf")) {
    SCOPED_TRACE(entry.path().string());
    const std::vector<char> bytes = read_bytes(entry.path());
    try {
      (void)load_gltf_from_memory(std::string_view(bytes.data(), bytes.size()), entry.path().string(),
                                  "/nonexistent-skyglass-fuzz");
    } catch (const SceneError&) {
    }
    ++replayed;
  }
  EXPECT_GT(replayed, 0u);
}

TEST(LoaderLimits, SceneFileFuzzRegressionsLoadOrThrowSceneError) {
  std::size_t replayed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(k_fuzz_regressions / "scene_file")) {
    SCOPED_TRACE(entry.path().string());
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    try {
      (void)file::compose(file::parse(text, entry.path().string()), std::filesystem::path(SKYGLASS_ASSET_DIR) / "scenes");
    } catch (const SceneError&) {
    }
    ++replayed;
  }
  EXPECT_GT(replayed, 0u);
}

TEST(LoaderLimits, SceneFileNumberTooLargeForADoubleIsAJsonError) {
  // Found by fuzz_scene_file: nlohmann throws out_of_range, not parse_error,
  // for 11e308, and it escaped the parser as a non-SceneError.
  EXPECT_THROW(
      {
        try {
          (void)file::parse("{\"skyglass_scene\": 11e308}", "big.json");
        } catch (const SceneError& e) {
          EXPECT_NE(std::string(e.what()).find("big.json: not valid JSON"), std::string::npos) << e.what();
          throw;
        }
      },
      SceneError);
}

TEST(LoaderLimits, PngChunkClaimingGigabytesIsRefusedBeforeDecoding) {
  // Found by fuzz_gltf: stb_image grew its buffer to an IDAT's declared
  // length (here 2 GB) before finding that the data is not there.
  ScratchDir dir;
  std::vector<uint8_t> png = png_header(4, 4);
  add_chunk(png, "IDAT", 0x7ffffff0u, {1, 2, 3, 4});
  const auto path = with_png(dir, png);
  expect_scene_error(path, {path.string(), "image", "corrupt PNG", "2147483632 bytes"});
}

TEST(LoaderLimits, HugeImageDimensionsAreRefusedBeforeDecoding) {
  ScratchDir dir;
  for (const auto& [w, h] : {std::pair{20000u, 4u}, std::pair{4u, 20000u}, std::pair{9000u, 9000u}}) {
    SCOPED_TRACE(std::to_string(w) + " x " + std::to_string(h));
    std::vector<uint8_t> png = png_header(w, h);
    add_chunk(png, "IEND", 0, {});
    const auto path = with_png(dir, png);
    expect_scene_error(path, {path.string(), std::to_string(w) + " x " + std::to_string(h), "downscale"});
  }
}

}  // namespace
