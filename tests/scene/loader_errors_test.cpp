// Broken input must give a SceneError that names the file and the problem:
// never a crash, an assert or an out-of-bounds read (the sanitizer build
// runs these too).
#include "test_support.hpp"

#include <random>

namespace {

using namespace skyglass::scene;
using namespace skyglass::scene::test;

TEST(LoaderErrors, MissingFileNamesThePath) {
  const std::string path = "/nonexistent/dir/missing.glb";
  expect_scene_error(path, {"scene file not found", path});
}

TEST(LoaderErrors, DirectoryIsRefused) {
  ScratchDir dir;
  expect_scene_error(dir.path(), {dir.path().string(), "not a regular file"});
}

TEST(LoaderErrors, EveryTruncationOfBoxGlbIsRefused) {
  ScratchDir dir;
  const auto bytes = read_bytes(k_assets / "Box/glTF-Binary/Box.glb");
  ASSERT_EQ(bytes.size(), 1664u);
  const auto path = dir / "Box.glb";
  // Every cut inside the header and JSON, then coarser steps through the bin chunk.
  for (std::size_t n = 0; n < bytes.size(); n += n < 1100 ? 1 : 7) {
    SCOPED_TRACE(n);
    write_bytes(path, bytes.data(), n);
    expect_scene_error(path, {path.string()});
  }
}

TEST(LoaderErrors, TruncatedGlbSaysTruncated) {
  ScratchDir dir;
  const auto bytes = read_bytes(k_assets / "Box/glTF-Binary/Box.glb");
  const auto path = dir / "Box.glb";
  write_bytes(path, bytes.data(), bytes.size() / 2);
  expect_scene_error(path, {path.string(), "truncated"});
}

TEST(LoaderErrors, TextFileNamedGltf) {
  ScratchDir dir;
  const auto path = dir / "notes.gltf";
  std::ofstream(path) << "These are not the droids you are looking for.\n";
  expect_scene_error(path, {path.string(), "is not a glTF/GLB file"});
}

TEST(LoaderErrors, JsonThatIsNotGltf) {
  ScratchDir dir;
  for (const char* text : {"{}", "[]", "42", "{\"asset\": 7}", "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": 5}"}) {
    SCOPED_TRACE(text);
    const auto path = dir / "x.gltf";
    std::ofstream(path) << text;
    expect_scene_error(path, {path.string()});
  }
}

TEST(LoaderErrors, RandomBytesNamedGlb) {
  ScratchDir dir;
  std::mt19937 rng(1234);
  std::vector<uint8_t> junk(4096);
  for (auto& b : junk) b = static_cast<uint8_t>(rng());
  const auto path = dir / "junk.glb";
  write_bytes(path, junk.data(), junk.size());
  expect_scene_error(path, {path.string(), "is not a glTF/GLB file"});
}

TEST(LoaderErrors, GlbMagicWithRandomBody) {
  ScratchDir dir;
  std::mt19937 rng(99);
  const auto path = dir / "junk.glb";
  for (int round = 0; round < 50; ++round) {
    std::vector<uint8_t> junk(64 + rng() % 512);
    for (auto& b : junk) b = static_cast<uint8_t>(rng());
    std::memcpy(junk.data(), "glTF\x02\0\0\0", 8);
    const uint32_t len = static_cast<uint32_t>(junk.size());
    std::memcpy(junk.data() + 8, &len, 4);
    write_bytes(path, junk.data(), junk.size());
    expect_scene_error(path, {path.string()});
  }
}

TEST(LoaderErrors, CorruptedBoxGlbBytesNeverCrash) {
  // Flip bytes in the binary chunk and JSON: each result either loads or
  // throws SceneError; the sanitizer build catches any bad read.
  ScratchDir dir;
  const auto original = read_bytes(k_assets / "Box/glTF-Binary/Box.glb");
  const auto path = dir / "Box.glb";
  std::mt19937 rng(7);
  for (int round = 0; round < 200; ++round) {
    auto bytes = original;
    for (int k = 0; k < 4; ++k) bytes[rng() % bytes.size()] = static_cast<char>(rng());
    write_bytes(path, bytes.data(), bytes.size());
    try {
      (void)load_gltf(path);
    } catch (const SceneError&) {
    }
  }
}

TEST(LoaderErrors, AccessorPastEndOfBuffer) {
  ScratchDir dir;
  GltfBuilder b = triangle();
  b.doc["accessors"][0]["count"] = 1000;  // 12 kB from a 36-byte view
  const auto path = b.write(dir / "oob.gltf");
  expect_scene_error(path, {path.string(), "accessor 0", "past the end"});
}

TEST(LoaderErrors, AccessorOffsetPastEndOfView) {
  ScratchDir dir;
  GltfBuilder b = triangle();
  b.doc["accessors"][0]["byteOffset"] = 32;
  const auto path = b.write(dir / "offset.gltf");
  expect_scene_error(path, {path.string(), "past the end"});
}

TEST(LoaderErrors, BufferViewPastEndOfBuffer) {
  ScratchDir dir;
  GltfBuilder b = triangle();
  b.doc["bufferViews"][0]["byteLength"] = 4096;
  const auto path = b.write(dir / "view.gltf");
  expect_scene_error(path, {path.string()});
}

TEST(LoaderErrors, ByteStrideSmallerThanElement) {
  ScratchDir dir;
  GltfBuilder b = triangle();
  b.doc["bufferViews"][0]["byteStride"] = 4;
  const auto path = b.write(dir / "stride.gltf");
  expect_scene_error(path, {path.string()});
}

TEST(LoaderErrors, IndexOutOfRange) {
  ScratchDir dir;
  GltfBuilder b = triangle();
  const int idx = b.add_accessor(b.add_view(std::vector<uint16_t>{0, 1, 7, 0}), k_u16, 3, "SCALAR");
  b.doc["meshes"][0]["primitives"][0]["indices"] = idx;
  const auto path = b.write(dir / "index.gltf");
  expect_scene_error(path, {path.string(), "value 7", "3 vertices"});
}

TEST(LoaderErrors, BadObjectReferences) {
  ScratchDir dir;
  const std::vector<std::pair<std::string, std::function<void(nlohmann::json&)>>> cases = {
      {"material", [](nlohmann::json& d) { d["meshes"][0]["primitives"][0]["material"] = 3; }},
      {"accessor", [](nlohmann::json& d) { d["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 9; }},
      {"mesh", [](nlohmann::json& d) { d["nodes"][0]["mesh"] = 4; }},
      {"node", [](nlohmann::json& d) { d["scenes"][0]["nodes"] = {0, 5}; }},
      {"bufferView", [](nlohmann::json& d) { d["accessors"][0]["bufferView"] = 12; }},
      {"cycle", [](nlohmann::json& d) { d["nodes"][0]["children"] = {0}; }},
      {"component type", [](nlohmann::json& d) { d["accessors"][1]["componentType"] = k_float; }},
  };
  for (const auto& [what, mutate] : cases) {
    SCOPED_TRACE(what);
    GltfBuilder b = triangle();
    mutate(b.doc);
    const auto path = b.write(dir / "ref.gltf");
    expect_scene_error(path, {path.string()});
  }
}

TEST(LoaderErrors, ExponentialNodeSharingIsCapped) {
  // Node i has node i+1 as its child twice: 2^40 instances from 41 nodes.
  ScratchDir dir;
  GltfBuilder b = triangle();
  b.doc["nodes"] = nlohmann::json::array();
  for (int i = 0; i < 40; ++i) b.doc["nodes"].push_back({{"children", {i + 1, i + 1}}});
  b.doc["nodes"].push_back({{"mesh", 0}});
  const auto path = b.write(dir / "dag.gltf");
  expect_scene_error(path, {path.string(), "node instances"});
}

TEST(LoaderErrors, UnknownRequiredExtensionIsNamed) {
  ScratchDir dir;
  GltfBuilder b = triangle();
  b.doc["extensionsUsed"] = {"EXT_made_up", "KHR_texture_transform"};
  b.doc["extensionsRequired"] = {"EXT_made_up", "KHR_texture_transform"};
  const auto path = b.write(dir / "ext.gltf");
  expect_scene_error(path, {path.string(), "EXT_made_up", "KHR_texture_transform"});
}

TEST(LoaderErrors, SupportedRequiredExtensionLoads) {
  ScratchDir dir;
  GltfBuilder b = triangle();
  b.doc["extensionsUsed"] = {"KHR_materials_emissive_strength"};
  b.doc["extensionsRequired"] = {"KHR_materials_emissive_strength"};
  const auto path = b.write(dir / "ext.gltf");
  EXPECT_EQ(load_gltf(path).draws.size(), 1u);
}

TEST(LoaderErrors, SceneWithoutTrianglesIsRefused) {
  ScratchDir dir;
  {
    GltfBuilder b = triangle();
    b.doc["meshes"][0]["primitives"][0]["mode"] = 1;  // LINES
    const auto path = b.write(dir / "lines.gltf");
    expect_scene_error(path, {path.string(), "nothing to draw", "LINES"});
  }
  {
    GltfBuilder b = triangle();
    b.doc["scenes"][0]["nodes"] = nlohmann::json::array();
    const auto path = b.write(dir / "empty.gltf");
    expect_scene_error(path, {path.string(), "nothing to draw"});
  }
}

TEST(LoaderErrors, NonFinitePositionIsRefused) {
  ScratchDir dir;
  GltfBuilder b = triangle();
  const float inf = std::numeric_limits<float>::infinity();
  b.doc["accessors"][0]["bufferView"] = b.add_view(std::vector<float>{0, 0, 0, inf, 0, 0, 0, 1, 0});
  const auto path = b.write(dir / "inf.gltf");
  expect_scene_error(path, {path.string(), "non-finite"});
}

}  // namespace
