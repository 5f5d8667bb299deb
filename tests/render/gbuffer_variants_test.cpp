// G-buffer material variants (passes/gbuffer_variant.hpp): each draw gets the
// pipeline that compiles in only the textures and alpha test its material
// uses. The frame must be the same, bit for bit, as with the general shader
// for every draw, on models that mix OPAQUE, MASK and BLEND materials with and
// without textures; a MASK material must still cut out its transparent texels.
#include "engine/renderer/gpu_scene.hpp"
#include "model_render.hpp"
#include "passes/gbuffer_variant.hpp"
#include "tests/support/vulkan_test.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>

namespace skyglass {
namespace {

class GbufferVariants : public test::VulkanTest {
 protected:
  scene::Scene load(const std::string& relative) {
    return scene::load_gltf(std::filesystem::path(SKYGLASS_ASSET_DIR) / "gltf" / relative);
  }
  static test::ShotOptions options(bool variants) {
    test::ShotOptions o;
    o.width = 160;
    o.height = 120;
    o.gbuffer_material_variants = variants;
    return o;
  }
  static void expect_identical(const renderer::Frame& a, const renderer::Frame& b) {
    ASSERT_EQ(a.radiance.size(), b.radiance.size());
    EXPECT_EQ(std::memcmp(a.radiance.data(), b.radiance.data(), a.radiance.size() * sizeof(float)), 0);
    EXPECT_EQ(std::memcmp(a.distance.data(), b.distance.data(), a.distance.size() * sizeof(float)), 0);
    EXPECT_EQ(a.ldr, b.ldr);
  }
};

// The variant follows the material: its own textures, and the alpha test only for MASK.
TEST_F(GbufferVariants, EachDrawGetsTheVariantOfItsMaterial) {
  const scene::Scene s = load("AlphaBlendModeTest/glTF-Binary/AlphaBlendModeTest.glb");
  const renderer::GpuScene gpu(ctx(), s);
  ASSERT_FALSE(gpu.opaque_draws().items.empty());
  std::set<uint32_t> keys;
  bool saw_mask = false, saw_opaque = false;
  for (const passes::DrawItem& item : gpu.opaque_draws().items) {
    const scene::Material& m = s.materials.at(item.material);
    const passes::GbufferVariant v = passes::GbufferVariant::of(item);
    EXPECT_EQ(v.alpha_test, m.alpha_mode == scene::AlphaMode::Mask) << m.name;
    EXPECT_EQ((v.textures >> MATERIAL_SLOT_BASE_COLOR) & 1u, m.base_color_texture.image >= 0 ? 1u : 0u) << m.name;
    EXPECT_EQ((v.textures >> MATERIAL_SLOT_NORMAL) & 1u, m.normal_texture.image >= 0 ? 1u : 0u) << m.name;
    EXPECT_EQ((v.textures >> MATERIAL_SLOT_EMISSIVE) & 1u, m.emissive_texture.image >= 0 ? 1u : 0u) << m.name;
    EXPECT_EQ((v.textures >> MATERIAL_SLOT_OCCLUSION) & 1u, m.occlusion_texture.image >= 0 ? 1u : 0u) << m.name;
    EXPECT_EQ((v.textures >> MATERIAL_SLOT_METALLIC_ROUGHNESS) & 1u,
              m.metallic_roughness_texture.image >= 0 ? 1u : 0u)
        << m.name;
    saw_mask |= v.alpha_test;
    saw_opaque |= !v.alpha_test;
    keys.insert(v.key());
  }
  EXPECT_TRUE(saw_mask && saw_opaque) << "the model has both OPAQUE and MASK materials";
  EXPECT_GE(keys.size(), 2u);
  // Distinct features give distinct pipelines; the general variant compiles in everything.
  EXPECT_NE((passes::GbufferVariant{0u, false}.key()), (passes::GbufferVariant{0u, true}.key()));
  EXPECT_NE((passes::GbufferVariant{1u, false}.key()), (passes::GbufferVariant{2u, false}.key()));
  EXPECT_EQ(passes::GbufferVariant{}.textures, passes::GbufferVariant::k_all_textures);
  EXPECT_TRUE(passes::GbufferVariant{}.alpha_test);
}

TEST_F(GbufferVariants, FramesMatchTheGeneralShaderBitForBit) {
  for (const char* model : {"AlphaBlendModeTest/glTF-Binary/AlphaBlendModeTest.glb",
                            "CesiumMilkTruck/glTF-Binary/CesiumMilkTruck.glb",
                            "TextureSettingsTest/glTF-Binary/TextureSettingsTest.glb", "BoxTextured/glTF-Binary/BoxTextured.glb",
                            "KenneyRacingKit/decoration-forest.glb"}) {
    SCOPED_TRACE(model);
    const scene::Scene s = load(model);
    const test::ModelShot variants = test::shoot(ctx(), s, options(true));
    const test::ModelShot general = test::shoot(ctx(), s, options(false));
    expect_identical(variants.frame, general.frame);
    uint64_t geometry = 0;
    for (float d : variants.frame.distance) geometry += std::isfinite(d);
    EXPECT_GT(geometry, 0u) << "the model is in the picture";
  }
}

// A MASK material's texels below the cutoff stay holes in the MASK variant:
// through them the camera sees the model's backdrop, farther away than the
// same draws forced OPAQUE (no alpha test compiled in), which hide it.
TEST_F(GbufferVariants, MaskVariantStillCutsOut) {
  const scene::Scene s = load("AlphaBlendModeTest/glTF-Binary/AlphaBlendModeTest.glb");
  scene::Scene opaque = s;
  for (scene::Material& m : opaque.materials)
    if (m.alpha_mode == scene::AlphaMode::Mask) m.alpha_mode = scene::AlphaMode::Opaque;
  const test::ModelShot masked = test::shoot(ctx(), s, options(true));
  const test::ModelShot solid = test::shoot(ctx(), opaque, options(true));
  ASSERT_EQ(masked.frame.distance.size(), solid.frame.distance.size());
  uint64_t holes = 0, nearer = 0;
  for (size_t i = 0; i < masked.frame.distance.size(); ++i) {
    holes += masked.frame.distance[i] > solid.frame.distance[i] + 1e-3f;
    nearer += masked.frame.distance[i] < solid.frame.distance[i] - 1e-3f;
  }
  EXPECT_GT(holes, 20u) << "pixels seen through the cut-outs";
  EXPECT_EQ(nearer, 0u) << "a cut-out never brings a surface nearer";
}

}  // namespace
}  // namespace skyglass
