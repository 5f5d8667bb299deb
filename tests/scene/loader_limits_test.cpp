// Loader limits (docs/loader-limits.md): absurd sizes and counts get a
// SceneError that says what is wrong before anything large is allocated.
// Inputs found by the fuzz targets (tests/fuzz) are kept in fuzz_regressions/
// and replayed here in the normal and sanitizer builds.
#include "test_support.hpp"

#include "engine/scene/scene_file_desc.hpp"

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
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

bool has_warning(const Scene& s, const std::string& needle) {
  for (const std::string& w : s.warnings)
    if (w.find(needle) != std::string::npos) return true;
  return false;
}

TEST(LoaderLimits, AbsurdAccessorCountsAreRefusedWithoutAllocating) {
  // Counts whose byte size overflows 64 bits must fail the range check, not
  // wrap around it or reach an allocation.
  ScratchDir dir;
  for (const uint64_t count : {uint64_t{1} << 32, uint64_t{1} << 62, uint64_t{0xffffffffffffffff} / 12 + 1}) {
    SCOPED_TRACE(count);
    GltfBuilder b = triangle();
    b.doc["accessors"][0]["count"] = count;
    const auto path = b.write(dir / "count.gltf");
    expect_scene_error(path, {path.string(), "accessor 0"});
  }
  {
    GltfBuilder b = triangle();
    b.doc["bufferViews"][0]["byteStride"] = 252;  // the spec's maximum, far past a 36-byte view
    const auto path = b.write(dir / "stride.gltf");
    expect_scene_error(path, {path.string(), "past the end"});
  }
  {
    GltfBuilder b = triangle();  // indices: 2^32 u16 values from an 8-byte view
    b.doc["accessors"][1]["count"] = uint64_t{1} << 32;
    const auto path = b.write(dir / "indices.gltf");
    expect_scene_error(path, {path.string(), "indices", "past the end"});
  }
}

TEST(LoaderLimits, NanPositionIsRefused) {
  ScratchDir dir;
  GltfBuilder b = triangle();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  b.doc["accessors"][0]["bufferView"] = b.add_view(std::vector<float>{0, 0, 0, 1, nan, 0, 0, 1, 0});
  const auto path = b.write(dir / "nan.gltf");
  expect_scene_error(path, {path.string(), "POSITION", "non-finite"});
}

TEST(LoaderLimits, BadNormalsAreReplacedByFlatOnes) {
  ScratchDir dir;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (const auto& normals : {std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, nan}, std::vector<float>{0, 0, 1, 0, 0, 0, 0, 0, 1}}) {
    GltfBuilder b = triangle();
    b.doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = b.add_accessor(b.add_view(normals), k_float, 3, "VEC3");
    const Scene s = load_gltf(b.write(dir / "normals.gltf"));
    EXPECT_TRUE(has_warning(s, "flat normals are generated instead"));
    ASSERT_EQ(s.vertices.size(), 3u);
    for (const Vertex& v : s.vertices) EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));  // the triangle's face normal
  }
}

TEST(LoaderLimits, NonFiniteTexcoordsAreIgnored) {
  ScratchDir dir;
  GltfBuilder b = triangle();
  const float inf = std::numeric_limits<float>::infinity();
  b.doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] =
      b.add_accessor(b.add_view(std::vector<float>{0, 0, inf, 0, 0, 1}), k_float, 3, "VEC2");
  const Scene s = load_gltf(b.write(dir / "uv.gltf"));
  EXPECT_TRUE(has_warning(s, "TEXCOORD_0 has a non-finite value"));
  for (const Vertex& v : s.vertices) EXPECT_EQ(v.uv, glm::vec2(0.0f));
}

TEST(LoaderLimits, ZeroAreaTrianglesAreDropped) {
  ScratchDir dir;
  {
    // Triangle 1 repeats a corner, triangle 2 has three corners on a line.
    GltfBuilder b = triangle();
    b.doc["accessors"][0]["bufferView"] =
        b.add_view(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0});
    b.doc["accessors"][0]["count"] = 4;
    b.doc["accessors"][1]["bufferView"] = b.add_view(std::vector<uint16_t>{0, 1, 2, 0, 1, 1, 0, 1, 3});
    b.doc["accessors"][1]["count"] = 9;
    const Scene s = load_gltf(b.write(dir / "degenerate.gltf"));
    EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();  // real exports have them: no noise
    ASSERT_EQ(s.primitives.size(), 1u);
    EXPECT_EQ(s.primitives[0].index_count, 3u);
    for (const Vertex& v : s.vertices) {
      EXPECT_TRUE(std::isfinite(v.normal.x + v.normal.y + v.normal.z));
      EXPECT_TRUE(std::isfinite(v.tangent.x + v.tangent.y + v.tangent.z + v.tangent.w));
    }
  }
  {
    // Only zero-area triangles: the primitive is skipped, and with nothing
    // else to draw the file is refused.
    GltfBuilder b = triangle();
    b.doc["accessors"][1]["bufferView"] = b.add_view(std::vector<uint16_t>{0, 0, 1, 0});
    const auto path = b.write(dir / "all_degenerate.gltf");
    expect_scene_error(path, {path.string(), "nothing to draw", "only 1 zero-area"});
  }
}

TEST(LoaderLimits, EmptyFilesAndScenesAreRefused) {
  ScratchDir dir;
  const std::vector<std::pair<std::string, std::function<void(nlohmann::json&)>>> cases = {
      {"no meshes", [](nlohmann::json& d) { d.erase("meshes"); d["nodes"][0].erase("mesh"); }},
      {"mesh without primitives", [](nlohmann::json& d) { d["meshes"][0]["primitives"] = nlohmann::json::array(); }},
      {"no nodes", [](nlohmann::json& d) { d.erase("nodes"); d.erase("scenes"); d.erase("scene"); }},
      {"empty scene", [](nlohmann::json& d) { d["scenes"][0]["nodes"] = nlohmann::json::array(); }},
      {"empty POSITION", [](nlohmann::json& d) { d["accessors"][0]["count"] = 0; d["meshes"][0]["primitives"][0].erase("indices"); }},
  };
  for (const auto& [what, mutate] : cases) {
    SCOPED_TRACE(what);
    GltfBuilder b = triangle();
    mutate(b.doc);
    const auto path = b.write(dir / "empty.gltf");
    expect_scene_error(path, {path.string(), "nothing to draw"});
  }
}

TEST(LoaderLimits, GltfNumberTooLargeForADoubleIsRefused) {
  ScratchDir dir;
  GltfBuilder b = triangle();
  const auto path = b.write(dir / "big.gltf");
  std::ifstream in(path);
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const std::size_t at = text.find("\"scene\": 0");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 11, "\"scene\": 1e999");
  std::ofstream(path) << text;
  expect_scene_error(path, {path.string()});
}

}  // namespace
