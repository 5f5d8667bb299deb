// Soak: SKYGLASS_SOAK_FRAMES (default 2000) frames through one Renderer with
// the camera orbiting and the sun moving every frame, and the scene reloaded
// from disk (load_gltf + load_scene, alternating Box and BoxTextured) every
// 250 frames. Resident memory (VmRSS) and the device allocator's counts are
// sampled after the first full reload cycle (warm-up: pipelines, LUTs,
// caches) and at the end; growth must stay under the bounds below, and
// device allocations and live Vulkan objects (engine/core/object_counts)
// with the same scene loaded must match exactly. Prints
// the figures. Label `soak`: not part of the default CTest run.
#include "engine/core/object_counts.hpp"
#include "engine/renderer/renderer.hpp"
#include "engine/scene/scene.hpp"
#include "engine/scene/view.hpp"
#include "tests/support/vulkan_test.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace skyglass {
namespace {

constexpr uint32_t k_reload_every = 250;
// Bounds on RSS growth between the warm-up sample and the end. Without the
// validation layer the engine's RSS is flat to 0.1 MiB (measured: +0.0 MiB
// over frames 500-2000 on lavapipe); the bound leaves room for malloc's
// arenas. The validation layer's own state grows with the frames it sees
// (measured: +6.6 MiB), so that run gets a looser bound.
constexpr double k_max_rss_growth_mib = 4.0;
constexpr double k_max_rss_growth_with_validation_mib = 24.0;

double resident_mib() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
  return -1.0;
}

uint32_t frames_to_run() {
  const char* env = std::getenv("SKYGLASS_SOAK_FRAMES");
  return env ? static_cast<uint32_t>(std::strtoul(env, nullptr, 10)) : 2000u;
}

// The soak loop on `ctx`; `label` prefixes the printed figures.
void soak(core::Context& ctx, const char* label, double max_rss_growth_mib) {
  const uint32_t frames = frames_to_run();
  ASSERT_GT(frames, 2 * k_reload_every) << "need more than two reload cycles";
  const std::string models[2] = {std::string(SKYGLASS_ASSET_DIR) + "/gltf/Box/glTF-Binary/Box.glb",
                                 std::string(SKYGLASS_ASSET_DIR) + "/gltf/BoxTextured/glTF/BoxTextured.gltf"};
  renderer::Renderer renderer(ctx);
  renderer::FrameSettings settings;
  settings.width = 96;
  settings.height = 64;
  settings.lighting = renderer::LightingMode::Atmosphere;
  settings.exposure_mode = skyglass::ExposureMode::Auto;

  scene::Scene scene;
  double rss_warm = 0.0;
  core::MemoryAllocator::Stats gpu_warm{}, gpu_last_box{};
  core::ObjectCounts objects_warm{}, objects_last_box{};
  for (uint32_t f = 0; f < frames; ++f) {
    if (f % k_reload_every == 0) {
      if (f > 0) std::printf("%s: frame %u: VmRSS %.1f MiB\n", label, f, resident_mib());
      scene = scene::load_gltf(models[(f / k_reload_every) % 2]);
      renderer.load_scene(scene);
    }
    if (f == 2 * k_reload_every) rss_warm = resident_mib();  // both scenes loaded once, every cache warm
    // Device allocations one frame after each load of Box (even cycles from
    // the second on): the first such sample against the last.
    if (f % k_reload_every == 1 && (f / k_reload_every) % 2 == 0 && f > 2 * k_reload_every - 1) {
      if (f / k_reload_every == 2) {
        gpu_warm = ctx.memory().stats();
        objects_warm = core::live_objects();
      }
      gpu_last_box = ctx.memory().stats();
      objects_last_box = core::live_objects();
    }
    const float t = static_cast<float>(f) / static_cast<float>(frames);
    const float orbit = 6.2831853f * 3.0f * t;
    scene::Camera cam;
    const glm::vec3 centre = scene.bounds.center();
    const glm::vec3 eye =
        centre + glm::vec3(3.0f * std::cos(orbit), 1.0f + std::sin(orbit * 0.5f), 3.0f * std::sin(orbit));
    cam.world = glm::inverse(glm::lookAt(eye, centre, glm::vec3(0, 1, 0)));
    cam.yfov = 0.8f;
    cam.znear = 0.05f;
    cam.zfar = 100.0f;
    // The sun climbs from -5 to 60 degrees and turns once around.
    const float elevation = glm::radians(-5.0f + 65.0f * t), azimuth = 6.2831853f * t;
    settings.sun_direction = glm::vec3(std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                                       std::cos(elevation) * std::cos(azimuth));
    const renderer::Frame frame = renderer.render(scene::camera_view(cam, 1.5f), settings);
    ASSERT_EQ(frame.ldr.size(), std::size_t{96} * 64 * 4) << "frame " << f;
    for (float v : frame.radiance) ASSERT_TRUE(std::isfinite(v)) << "frame " << f << " has a non-finite pixel";
  }
  const double rss_end = resident_mib();
  std::printf("%s: %u frames, %u reloads; VmRSS %.1f MiB after warm-up (frame %u), %.1f MiB at the end: %+.1f MiB\n",
              label, frames, (frames + k_reload_every - 1) / k_reload_every, rss_warm, 2 * k_reload_every, rss_end,
              rss_end - rss_warm);
  std::printf(
      "%s: device memory with Box loaded, first vs last reload: used %llu -> %llu bytes, "
      "allocations %u -> %u, blocks %u -> %u\n",
      label, static_cast<unsigned long long>(gpu_warm.used_bytes),
      static_cast<unsigned long long>(gpu_last_box.used_bytes), gpu_warm.allocation_count,
      gpu_last_box.allocation_count, gpu_warm.block_count, gpu_last_box.block_count);
  std::printf("%s: live Vulkan objects with Box loaded, first vs last reload: %lld (%s) -> %lld (%s)\n", label,
              static_cast<long long>(objects_warm.total()), objects_warm.describe().c_str(),
              static_cast<long long>(objects_last_box.total()), objects_last_box.describe().c_str());
  EXPECT_LT(rss_end - rss_warm, max_rss_growth_mib);
  // The same scene loaded again must hold exactly the same Vulkan objects.
  EXPECT_EQ(objects_last_box, objects_warm) << objects_warm.describe() << " -> " << objects_last_box.describe();
  // Reloading the same scene must leave the device allocations exactly as they were.
  EXPECT_EQ(gpu_last_box.allocation_count, gpu_warm.allocation_count);
  EXPECT_EQ(gpu_last_box.used_bytes, gpu_warm.used_bytes);
  EXPECT_EQ(gpu_last_box.block_count, gpu_warm.block_count);
}

class SoakTest : public test::VulkanTest {};

// With validation and synchronization validation, like every Vulkan test.
TEST_F(SoakTest, MemoryStaysFlatOverManyFramesAndReloads) {
  soak(ctx(), "soak (validation on)", k_max_rss_growth_with_validation_mib);
}

// The same without the validation layer: the engine's growth alone.
TEST(SoakWithoutValidation, MemoryStaysFlatOverManyFramesAndReloads) {
  core::ContextOptions options = test::test_context_options();
  options.validation = false;
  core::Context ctx(options);
  soak(ctx, "soak (validation off)", k_max_rss_growth_mib);
}

}  // namespace
}  // namespace skyglass
