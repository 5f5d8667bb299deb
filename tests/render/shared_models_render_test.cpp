// Every model of the shared pool (../shared/assets/gltf, skipped when absent)
// loads and renders on lavapipe without a single validation message, or is
// refused with a message naming the required extension it lacks (the
// expected outcome for ClearCoatCarPaint: KHR_materials_clearcoat).
#include "model_render.hpp"
#include "tests/support/vulkan_test.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace skyglass {
namespace {

std::vector<std::filesystem::path> shared_models() {
  std::vector<std::filesystem::path> out;
  const std::filesystem::path root = SKYGLASS_SHARED_ASSET_DIR;
  if (!std::filesystem::is_directory(root)) return out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    const auto ext = e.path().extension();
    if (e.is_regular_file() && (ext == ".glb" || ext == ".gltf")) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

class SharedModelsRender : public test::VulkanTest {};

TEST_F(SharedModelsRender, EveryModelRendersWithoutValidationMessages) {
  const auto models = shared_models();
  if (models.empty()) GTEST_SKIP() << "no shared model pool at " << SKYGLASS_SHARED_ASSET_DIR;
  int rendered = 0, refused = 0;
  for (const auto& path : models) {
    SCOPED_TRACE(path.string());
    scene::Scene s;
    try {
      s = scene::load_gltf(path);
    } catch (const scene::SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("requires the glTF extension"), std::string::npos) << e.what();
      ++refused;
      continue;
    }
    test::ShotOptions o;
    o.width = 64;
    o.height = 48;
    o.from = glm::vec3(0.6f, 0.5f, 1.0f);
    o.orthographic = false;
    const test::ModelShot shot = test::shoot(ctx(), s, o);
    const auto& v = ctx().validation();
    EXPECT_EQ(v.error_count() + v.warning_count(), 0u);
    for (const std::string& m : v.messages()) ADD_FAILURE() << m;
    ctx().validation().reset();
    for (float x : shot.frame.radiance) ASSERT_TRUE(std::isfinite(x));
    // A drawable model covers some pixels, unless it is all BLEND (drawn later).
    if (!std::all_of(s.draws.begin(), s.draws.end(), [&](const scene::Draw& d) {
          return s.materials[s.primitives[d.primitive].material].alpha_mode == scene::AlphaMode::Blend;
        })) {
      EXPECT_TRUE(std::any_of(shot.frame.distance.begin(), shot.frame.distance.end(),
                              [](float z) { return std::isfinite(z); }));
    }
    ++rendered;
  }
  std::printf("shared pool: %d rendered, %d refused for required extensions\n", rendered, refused);
  EXPECT_GT(rendered, 0);
  EXPECT_LE(refused, 1);  // ClearCoatCarPaint only
}

}  // namespace
}  // namespace skyglass
