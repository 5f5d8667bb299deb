// Helpers for the loader tests: a scratch directory per test and a tiny
// glTF writer, so broken files can be built in a few lines instead of
// being checked in.
#pragma once

#include "engine/scene/scene.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace skyglass::scene::test {

inline const std::filesystem::path k_assets = std::filesystem::path(SKYGLASS_ASSET_DIR) / "gltf";
inline const std::filesystem::path k_shared_assets = SKYGLASS_SHARED_ASSET_DIR;

/// A fresh directory for one test, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("skyglass_test_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

inline std::vector<char> read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_bytes(const std::filesystem::path& p, const void* data, std::size_t size) {
  std::ofstream out(p, std::ios::binary);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
}

inline std::string base64(const std::vector<uint8_t>& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const uint32_t v = uint32_t(in[i]) << 16 | uint32_t(in[i + 1]) << 8 | in[i + 2];
    for (int s = 18; s >= 0; s -= 6) out += k[(v >> s) & 63];
  }
  if (i + 1 == in.size()) {
    const uint32_t v = uint32_t(in[i]) << 16;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == in.size()) {
    const uint32_t v = uint32_t(in[i]) << 16 | uint32_t(in[i + 1]) << 8;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += k[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

/// Builds a glTF document with one embedded buffer. Add data, views and
/// accessors, then meshes and nodes directly in `doc`.
struct GltfBuilder {
  nlohmann::json doc = {{"asset", {{"version", "2.0"}}},
                        {"buffers", nlohmann::json::array()},
                        {"bufferViews", nlohmann::json::array()},
                        {"accessors", nlohmann::json::array()}};
  std::vector<uint8_t> bin;

  template <class T>
  int add_view(const std::vector<T>& data, int stride = 0) {
    while (bin.size() % 4) bin.push_back(0);
    const std::size_t offset = bin.size();
    bin.resize(offset + data.size() * sizeof(T));
    std::memcpy(bin.data() + offset, data.data(), data.size() * sizeof(T));
    nlohmann::json v = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", data.size() * sizeof(T)}};
    if (stride) v["byteStride"] = stride;
    doc["bufferViews"].push_back(v);
    return static_cast<int>(doc["bufferViews"].size() - 1);
  }
  int add_accessor(int view, int component_type, std::size_t count, const char* type, std::size_t offset = 0,
                   bool normalized = false) {
    nlohmann::json a = {{"bufferView", view}, {"componentType", component_type}, {"count", count}, {"type", type}};
    if (offset) a["byteOffset"] = offset;
    if (normalized) a["normalized"] = true;
    doc["accessors"].push_back(a);
    return static_cast<int>(doc["accessors"].size() - 1);
  }
  /// A node list scene with one node per mesh.
  std::filesystem::path write(const std::filesystem::path& path) {
    doc["buffers"] = nlohmann::json::array(
        {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}});
    std::ofstream(path) << doc.dump(1);
    return path;
  }
};

constexpr int k_float = 5126, k_u8 = 5121, k_u16 = 5123, k_u32 = 5125, k_i8 = 5120;

/// One triangle (3 float positions, u16 indices) in mesh 0 of node 0 of
/// scene 0. Returns the builder so tests can break it before writing.
inline GltfBuilder triangle() {
  GltfBuilder b;
  const int pos = b.add_accessor(b.add_view(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}), k_float, 3, "VEC3");
  b.doc["accessors"][pos]["min"] = {0, 0, 0};
  b.doc["accessors"][pos]["max"] = {1, 1, 0};
  const int idx = b.add_accessor(b.add_view(std::vector<uint16_t>{0, 1, 2, 0}), k_u16, 3, "SCALAR");
  b.doc["meshes"] = {{{"name", "tri"}, {"primitives", {{{"attributes", {{"POSITION", pos}}}, {"indices", idx}}}}}};
  b.doc["nodes"] = {{{"mesh", 0}}};
  b.doc["scenes"] = {{{"nodes", {0}}}};
  b.doc["scene"] = 0;
  return b;
}

/// Expects load_gltf to throw SceneError whose message contains every needle.
inline void expect_scene_error(const std::filesystem::path& path, const std::vector<std::string>& needles) {
  try {
    (void)load_gltf(path);
    ADD_FAILURE() << "load_gltf(" << path << ") did not throw";
  } catch (const SceneError& e) {
    const std::string msg = e.what();
    for (const auto& n : needles) EXPECT_NE(msg.find(n), std::string::npos) << "'" << n << "' not in: " << msg;
  }
}

}  // namespace skyglass::scene::test
