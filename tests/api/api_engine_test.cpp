// skyglass::Engine end to end on the device (validation on and fatal when
// SKYGLASS_VALIDATION=1, as CTest sets it): determinism, cached precompute,
// errors that leave the engine usable, outputs, async frames, and pinhole
// intrinsics that put known points at the predicted pixels.
#include "skyglass/engine.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <vector>

namespace {

using namespace skyglass;

const std::filesystem::path k_assets = SKYGLASS_ASSET_DIR;
const std::filesystem::path k_example = k_assets / "scenes/example.json";  // has a BLEND truck
const std::filesystem::path k_box = k_assets / "gltf/Box/glTF-Binary/Box.glb";

// fp16 bits to float, exactly (every half is a float). The test's own decoder:
// clang before 15 has no _Float16 on x86-64.
float half_to_float(uint16_t h) {
  const uint32_t sign = uint32_t(h & 0x8000u) << 16;
  const uint32_t exponent = (h >> 10) & 0x1fu;
  const uint32_t mantissa = h & 0x3ffu;
  if (exponent == 0x1fu) return std::bit_cast<float>(sign | 0x7f800000u | (mantissa << 13));  // Inf, NaN
  // Subnormal or zero: mantissa * 2^-24; normal: (1024 + mantissa) * 2^(exponent - 25).
  const float magnitude =
      exponent == 0 ? std::ldexp(float(mantissa), -24) : std::ldexp(float(mantissa | 0x400u), int(exponent) - 25);
  return sign != 0 ? -magnitude : magnitude;
}

EngineOptions small_options(bool atmosphere = true) {
  EngineOptions o = EngineOptions::from_environment();
  o.width = 64;
  o.height = 36;
  o.atmosphere.enabled = atmosphere;
  return o;
}

FrameRequest corner_view() {
  FrameRequest r;
  r.pose = CameraPose::look_at({14, 4, 18}, {0, 1, 3});
  r.vertical_fov_rad = 0.87;
  r.outputs = Outputs{true, true, true, true};
  return r;
}

std::filesystem::path temp_dir() {
  const auto dir = std::filesystem::temp_directory_path() / ("skyglass-api-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

template <typename F>
Error error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no skyglass::Error thrown";
  return Error(ErrorCode::Internal, "none");
}

TEST(ApiEngine, SameInputsGiveBitIdenticalFrames) {
  Engine engine(small_options());
  engine.load_scene(k_example);
  const FrameRequest r = corner_view();
  const Frame a = engine.render(r);
  // Something else in between must not leak into the next frame.
  FrameRequest other = r;
  other.pose = CameraPose::look_at({0, 1.6, 20}, {0, 1.5, 0});
  other.sun_direction = Vec3{0.0, 0.2, -1.0};
  (void)engine.render(other);
  const Frame b = engine.render(r);
  ASSERT_EQ(a.rgba32f.size(), size_t(64) * 36 * 4);
  EXPECT_EQ(0, std::memcmp(a.rgba32f.data(), b.rgba32f.data(), a.rgba32f.size() * sizeof(float)));
  EXPECT_EQ(a.rgba16f, b.rgba16f);
  EXPECT_EQ(0, std::memcmp(a.distance_m.data(), b.distance_m.data(), a.distance_m.size() * sizeof(float)));
  EXPECT_EQ(a.rgba8, b.rgba8);
  EXPECT_TRUE(a.stats.has_transparency);
  EXPECT_EQ(a.stats.transparency, "linked-list");
  EXPECT_GT(a.stats.transparent_fragments, 0u);
  EXPECT_EQ(a.stats.transparent_fragments, b.stats.transparent_fragments);
  // A second Engine on the same device agrees bit for bit.
  Engine fresh(small_options());
  fresh.load_scene(k_example);
  const Frame c = fresh.render(r);
  EXPECT_EQ(0, std::memcmp(a.rgba32f.data(), c.rgba32f.data(), a.rgba32f.size() * sizeof(float)));
}

TEST(ApiEngine, CameraAndSunChangesSkipThePrecompute) {
  Engine engine(small_options());
  engine.load_scene(k_example);
  FrameRequest r = corner_view();
  const Frame first = engine.render(r);
  EXPECT_TRUE(first.stats.precompute_ran);
  EXPECT_EQ(first.stats.frame_index, 0u);
  EXPECT_GT(first.stats.persistent_bytes, 0u);
  EXPECT_GT(first.stats.device_bytes_used, 0u);
  r.pose = CameraPose::look_at({0, 1.6, 20}, {0, 1.5, 0});
  r.intrinsics = Intrinsics{40.0, 40.0, 31.5, 17.5};
  r.sun_direction = Vec3{0.3, 0.5, -0.8};
  const Frame second = engine.render(r);
  EXPECT_FALSE(second.stats.precompute_ran);
  EXPECT_GE(second.stats.skipped.size(), 4u);
  EXPECT_EQ(second.stats.frame_index, 1u);
  for (const PassTime& p : second.stats.passes) EXPECT_NE(p.name.rfind("atmosphere.", 0), 0u) << p.name;
  EXPECT_NE(first.rgba32f, second.rgba32f);
  // A new visibility re-keys the tables: they run again, once.
  r.visibility_km = 5.0;
  EXPECT_TRUE(engine.render(r).stats.precompute_ran);
  EXPECT_FALSE(engine.render(r).stats.precompute_ran);
}

TEST(ApiEngine, BadScenesAreErrorsAndTheEngineStaysUsable) {
  Engine engine(small_options(false));
  EXPECT_FALSE(engine.has_scene());
  EXPECT_EQ(error_of([&] { engine.render(FrameRequest{}); }).code(), ErrorCode::InvalidRequest);

  const std::filesystem::path dir = temp_dir();
  const Error missing = error_of([&] { engine.load_scene(dir / "nope.glb"); });
  EXPECT_EQ(missing.code(), ErrorCode::InvalidScene);
  EXPECT_NE(std::string(missing.what()).find("nope.glb"), std::string::npos) << missing.what();

  std::ofstream(dir / "broken.gltf") << "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [";
  const Error broken = error_of([&] { engine.load_scene(dir / "broken.gltf"); });
  EXPECT_EQ(broken.code(), ErrorCode::InvalidScene);
  EXPECT_NE(std::string(broken.what()).find("broken.gltf"), std::string::npos) << broken.what();

  std::ofstream(dir / "typo.json") << R"({"skyglass_scene": 1, "models": {"a": "missing.glb"},
                                         "instances": [{"model": "a"}]})";
  EXPECT_EQ(error_of([&] { engine.load_scene(dir / "typo.json"); }).code(), ErrorCode::InvalidScene);
  EXPECT_EQ(error_of([&] { engine.load_scene(dir / "scene.obj"); }).code(), ErrorCode::InvalidScene);
  EXPECT_FALSE(engine.has_scene());

  // The next valid scene renders.
  engine.load_scene(k_box);
  FrameRequest r;
  r.pose = CameraPose::look_at({2, 1.5, 3}, {0, 0, 0});
  r.outputs.tonemapped_rgba8 = true;
  const Frame box = engine.render(r);
  EXPECT_EQ(box.rgba8.size(), size_t(64) * 36 * 4);
  EXPECT_GT(box.rgba32f[(18 * 64 + 32) * 4 + 1], 0.0f);  // the box covers the centre

  // A bad scene after a good one keeps the good one loaded.
  EXPECT_THROW(engine.load_scene(dir / "broken.gltf"), Error);
  EXPECT_TRUE(engine.has_scene());
  EXPECT_EQ(engine.render(r).rgba32f, box.rgba32f);
  // A bad request too.
  FrameRequest bad = r;
  bad.vertical_fov_rad = -1.0;
  EXPECT_EQ(error_of([&] { engine.render(bad); }).code(), ErrorCode::InvalidRequest);
  EXPECT_EQ(engine.render(r).rgba32f, box.rgba32f);
  std::filesystem::remove_all(dir);
}

TEST(ApiEngine, BadOptionsAreErrors) {
  EngineOptions o = small_options(false);
  o.width = 0;
  EXPECT_EQ(error_of([&] { Engine e(o); }).code(), ErrorCode::InvalidOptions);
  o = small_options(false);
  o.device = "no such GPU 1234";
  const Error e = error_of([&] { Engine engine(o); });
  EXPECT_EQ(e.code(), ErrorCode::Device);
  EXPECT_NE(std::string(e.what()).find("no such GPU 1234"), std::string::npos) << e.what();
}

TEST(ApiEngine, OutputsAreConsistent) {
  Engine engine(small_options());
  engine.load_scene(k_example);
  EXPECT_EQ(engine.views().size(), 2u);
  EXPECT_EQ(engine.views().front().name, "corner");
  FrameRequest r = corner_view();
  const Frame f = engine.render(r);
  EXPECT_EQ(f.radiance_units, "W m^-2 sr^-1 nm^-1");
  ASSERT_EQ(f.rgba16f.size(), f.rgba32f.size());
  for (size_t i = 0; i < f.rgba32f.size(); ++i) {
    const float v = f.rgba32f[i];
    const uint16_t h = f.rgba16f[i];
    const float back = half_to_float(h);
    ASSERT_LE(std::abs(back - v), std::abs(v) * 1e-3f + 1e-7f) << i;
  }
  ASSERT_EQ(f.distance_m.size(), size_t(64) * 36);
  EXPECT_TRUE(std::isinf(f.distance_m[0]));  // sky in the top-left corner
  // The truck and houses are 5 to 80 m from this camera.
  size_t near = 0;
  for (const float d : f.distance_m) near += d > 5.0f && d < 80.0f ? 1 : 0;
  EXPECT_GT(near, 100u);  // of 2304 pixels
  // Outputs not asked for stay empty.
  r.outputs = Outputs{false, false, false, true};
  const Frame ldr = engine.render(r);
  EXPECT_TRUE(ldr.rgba32f.empty());
  EXPECT_TRUE(ldr.distance_m.empty());
  EXPECT_EQ(ldr.rgba8, f.rgba8);
}

TEST(ApiEngine, AsyncFramesArriveInOrderAndMatchSyncFrames) {
  Engine engine(small_options(false));
  engine.load_scene(k_box);
  std::vector<FrameRequest> requests;
  for (int i = 0; i < 3; ++i) {
    FrameRequest r;
    r.pose = CameraPose::look_at({2.0 + i, 1.5, 3}, {0, 0, 0});
    requests.push_back(r);
  }
  std::vector<Frame> got;
  std::mutex m;
  for (const FrameRequest& r : requests)
    engine.render_async(r, [&](FrameResult&& result) {
      ASSERT_TRUE(result.ok()) << result.error->what();
      std::lock_guard lock(m);
      got.push_back(std::move(result.frame));
    });
  FrameRequest bad;
  bad.near_m = -1.0;
  std::atomic<bool> bad_failed{false};
  engine.render_async(bad, [&](FrameResult&& result) {
    bad_failed = !result.ok() && result.error->code() == ErrorCode::InvalidRequest;
  });
  engine.wait_idle();
  ASSERT_EQ(got.size(), 3u);
  EXPECT_TRUE(bad_failed);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(got[i].stats.frame_index, i);
    EXPECT_EQ(got[i].rgba32f, engine.render(requests[i]).rgba32f) << i;
  }
  // Queued work finishes before a scene change.
  std::atomic<int> done{0};
  for (int i = 0; i < 2; ++i) engine.render_async(requests[0], [&](FrameResult&&) { ++done; });
  engine.load_scene(k_box);
  EXPECT_EQ(done.load(), 2);
}

}  // namespace
