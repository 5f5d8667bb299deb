// Resource exhaustion: a frame that needs more device memory than the budget
// (or than the device's heap) fails with an error naming the resource and the
// size it asked for, and the same Renderer then renders a small frame exactly
// as before: nothing half-allocated stays behind.
#include "engine/core/memory.hpp"
#include "engine/core/object_counts.hpp"
#include "engine/renderer/renderer.hpp"
#include "engine/scene/scene.hpp"
#include "engine/scene/view.hpp"
#include "tests/support/vulkan_test.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

namespace skyglass {
namespace {

class MemoryExhaustionTest : public test::VulkanTest {
 protected:
  renderer::Frame render(renderer::Renderer& r, const scene::Scene& scene, uint32_t w, uint32_t h) {
    scene::Camera cam;
    cam.world = glm::inverse(glm::lookAt(glm::vec3(1.6f, 1.2f, 2.0f), scene.bounds.center(), glm::vec3(0, 1, 0)));
    cam.yfov = 0.7f;
    cam.znear = 0.05f;
    cam.zfar = 100.0f;
    renderer::FrameSettings settings;
    settings.width = w;
    settings.height = h;
    settings.sun_direction = glm::normalize(glm::vec3(1.0f, 0.25f, 0.05f));
    return r.render(scene::camera_view(cam, float(w) / float(h)), settings);
  }
  void TearDown() override {
    ctx().memory().set_budget(0);
    test::VulkanTest::TearDown();
  }
};

// From "allocating 16.0 MiB (16777216 bytes) for 'readback.radiance' exceeds ...":
// the byte count, when the message also names a resource; 0 otherwise. (No
// std::regex: GCC 12's regex trips -Wmaybe-uninitialized in the ASan build.)
uint64_t bytes_asked_for_named_resource(const std::string& message) {
  const size_t open = message.find("allocating ");
  const size_t bytes = message.find(" bytes) for '", open);
  if (open == std::string::npos || bytes == std::string::npos) return 0;
  const size_t name_end = message.find("' exceeds", bytes + 13);
  if (name_end == std::string::npos || name_end == bytes + 13) return 0;  // no name between the quotes
  const size_t digits = message.rfind('(', bytes);
  if (digits == std::string::npos || digits < open) return 0;
  const std::string number = message.substr(digits + 1, bytes - digits - 1);
  if (number.empty() || number.find_first_not_of("0123456789") != std::string::npos) return 0;
  return std::stoull(number);
}

bool same_pixels(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST_F(MemoryExhaustionTest, OverBudgetFrameFailsWithItsResourceAndTheRendererStaysUsable) {
  const scene::Scene scene = scene::load_gltf(std::string(SKYGLASS_ASSET_DIR) + "/gltf/Box/glTF-Binary/Box.glb");
  renderer::Renderer r(ctx());
  r.load_scene(scene);
  const renderer::Frame before = render(r, scene, 64, 48);
  const core::ObjectCounts objects_before = core::live_objects();
  const uint64_t used_before = ctx().memory().stats().used_bytes;

  // Room for a few small targets, not for one 1024x1024 RGBA32F image (16 MiB).
  ctx().memory().set_budget(used_before + 8ull * 1024 * 1024);
  try {
    render(r, scene, 1024, 1024);
    FAIL() << "a 1024x1024 frame fit into an 8 MiB budget";
  } catch (const core::OutOfBudget& e) {
    const std::string message = e.what();
    std::printf("refused: %s\n", message.c_str());
    EXPECT_GE(bytes_asked_for_named_resource(message), 16ull * 1024 * 1024) << message;
    EXPECT_NE(message.find("budget"), std::string::npos) << message;
  }
  // Whatever the failed frame allocated was given back.
  EXPECT_EQ(ctx().memory().stats().used_bytes, used_before);

  const renderer::Frame after = render(r, scene, 64, 48);
  EXPECT_TRUE(same_pixels(after.radiance, before.radiance)) << "the frame after the failure differs";
  EXPECT_EQ(core::live_objects(), objects_before)
      << objects_before.describe() << " -> " << core::live_objects().describe();
}

// Without any budget, a 16384x16384 frame needs more than lavapipe's 2 GiB heap
// (or its maxMemoryAllocationSize): a clear error, not a crash or an
// over-committed host. A device big enough to render it may; either way the
// Renderer renders the small frame exactly as before.
TEST_F(MemoryExhaustionTest, FrameLargerThanTheDeviceFailsCleanly) {
  const scene::Scene scene = scene::load_gltf(std::string(SKYGLASS_ASSET_DIR) + "/gltf/Box/glTF-Binary/Box.glb");
  renderer::Renderer r(ctx());
  r.load_scene(scene);
  const renderer::Frame before = render(r, scene, 64, 48);
  uint64_t heap_bytes = 0;
  for (uint32_t i = 0; i < ctx().memory().properties().memoryHeapCount; ++i)
    heap_bytes = std::max<uint64_t>(heap_bytes, ctx().memory().properties().memoryHeaps[i].size);
  // One RGBA32F target of this size is 4 GiB; the G-buffer alone holds several.
  if (heap_bytes >= (uint64_t(64) << 30)) GTEST_SKIP() << "the device's heap holds a 16384x16384 frame";
  try {
    render(r, scene, 16384, 16384);
    FAIL() << "a 16384x16384 frame fit into " << heap_bytes << " bytes of device heap";
  } catch (const core::VulkanError& e) {
    const std::string message = e.what();
    std::printf("refused: %s\n", message.c_str());
    EXPECT_EQ(e.result(), VK_ERROR_OUT_OF_DEVICE_MEMORY) << message;
    EXPECT_NE(message.find("'"), std::string::npos) << "the error names no resource: " << message;
    EXPECT_NE(message.find("GiB"), std::string::npos) << "the error gives no size: " << message;
  }
  const renderer::Frame after = render(r, scene, 64, 48);
  EXPECT_TRUE(same_pixels(after.radiance, before.radiance)) << "the frame after the failure differs";
}

}  // namespace
}  // namespace skyglass
