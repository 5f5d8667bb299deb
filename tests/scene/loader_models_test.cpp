// The loader on real models: the repo's assets (always present) and the
// shared model pool (skipped when this checkout has none).
#include "test_support.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

namespace {

using namespace skyglass::scene;
using namespace skyglass::scene::test;

void expect_consistent(const Scene& s) {
  ASSERT_FALSE(s.materials.empty());
  for (const Primitive& p : s.primitives) {
    EXPECT_EQ(p.index_count % 3, 0u);
    ASSERT_LE(uint64_t{p.first_index} + p.index_count, s.indices.size());
    ASSERT_LE(uint64_t(p.vertex_offset) + p.vertex_count, s.vertices.size());
    EXPECT_LT(p.material, s.materials.size());
    for (uint32_t i = 0; i < p.index_count; ++i) ASSERT_LT(s.indices[p.first_index + i], p.vertex_count);
  }
  for (const Draw& d : s.draws) ASSERT_LT(d.primitive, s.primitives.size());
  for (const Material& m : s.materials)
    for (const TextureRef* t : {&m.base_color_texture, &m.metallic_roughness_texture, &m.emissive_texture,
                                &m.normal_texture, &m.occlusion_texture}) {
      EXPECT_LT(t->image, static_cast<int32_t>(s.images.size()));
      EXPECT_LT(t->sampler, static_cast<int32_t>(s.samplers.size()));
    }
  for (const ImageData& img : s.images) EXPECT_EQ(img.rgba8.size(), size_t{img.width} * img.height * 4);
  EXPECT_FALSE(s.bounds.empty());
}

void expect_near(glm::vec3 a, glm::vec3 b, float tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(LoaderModels, BoxGlb) {
  const Scene s = load_gltf(k_assets / "Box/glTF-Binary/Box.glb");
  expect_consistent(s);
  EXPECT_EQ(s.vertices.size(), 24u);
  EXPECT_EQ(s.indices.size(), 36u);
  ASSERT_EQ(s.draws.size(), 1u);
  ASSERT_EQ(s.materials.size(), 1u);  // the file's own; no default needed
  EXPECT_EQ(s.materials[0].name, "Red");
  EXPECT_NEAR(s.materials[0].base_color_factor.r, 0.8f, 1e-6f);
  EXPECT_EQ(s.materials[0].metallic_factor, 0.0f);
  EXPECT_EQ(s.materials[0].roughness_factor, 1.0f);
  // The root node's matrix turns Z-up into Y-up; the box stays the unit cube.
  expect_near(s.bounds.min, glm::vec3(-0.5f), 1e-5f);
  expect_near(s.bounds.max, glm::vec3(0.5f), 1e-5f);
  EXPECT_FALSE(s.draws[0].flips_winding);
  EXPECT_FALSE(s.has_blend_materials());
  for (const Vertex& v : s.vertices) EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
  EXPECT_TRUE(s.warnings.empty());
}

TEST(LoaderModels, BoxGltfWithExternalBinMatchesGlb) {
  const Scene a = load_gltf(k_assets / "Box/glTF/Box.gltf");
  const Scene b = load_gltf(k_assets / "Box/glTF-Binary/Box.glb");
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  EXPECT_EQ(a.indices, b.indices);
  for (std::size_t i = 0; i < a.vertices.size(); ++i) EXPECT_EQ(a.vertices[i].position, b.vertices[i].position);
}

TEST(LoaderModels, BoxTexturedHasDecodedImage) {
  for (const char* file : {"BoxTextured/glTF-Binary/BoxTextured.glb", "BoxTextured/glTF/BoxTextured.gltf"}) {
    SCOPED_TRACE(file);
    const Scene s = load_gltf(k_assets / file);
    expect_consistent(s);
    ASSERT_EQ(s.images.size(), 1u);
    EXPECT_EQ(s.images[0].width, 256u);  // CesiumLogoFlat.png
    EXPECT_EQ(s.images[0].height, 256u);
    const auto& px = s.images[0].rgba8;
    EXPECT_TRUE(std::any_of(px.begin(), px.end(), [](uint8_t v) { return v != 0; }));
    EXPECT_EQ(px[3], 255);  // RGB source: alpha filled in
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].base_color_texture.image, 0);
    EXPECT_EQ(s.materials[0].base_color_texture.texcoord, 0u);
    // Some UVs are non-zero: TEXCOORD_0 was read.
    EXPECT_TRUE(std::any_of(s.vertices.begin(), s.vertices.end(), [](const Vertex& v) { return v.uv != glm::vec2(0); }));
  }
}

TEST(LoaderModels, CesiumMilkTruck) {
  const Scene s = load_gltf(k_assets / "CesiumMilkTruck/glTF-Binary/CesiumMilkTruck.glb");
  expect_consistent(s);
  EXPECT_GT(s.draws.size(), 1u);
  EXPECT_GE(s.materials.size(), 4u);
  EXPECT_EQ(s.images.size(), 1u);
  const glm::vec3 size = s.bounds.extent();
  // About 2.8 x 2.7 x 4.9 m in some axis order.
  const float longest = std::max({size.x, size.y, size.z});
  const float shortest = std::min({size.x, size.y, size.z});
  EXPECT_GT(longest, 3.5f);
  EXPECT_LT(longest, 7.0f);
  EXPECT_GT(shortest, 1.5f);
  EXPECT_FALSE(s.has_blend_materials());
}

TEST(LoaderModels, KenneyTilesUseExternalTextureFromGlb) {
  for (const auto& entry : std::filesystem::directory_iterator(k_assets / "KenneyCityBuilder")) {
    if (entry.path().extension() != ".glb") continue;
    SCOPED_TRACE(entry.path().string());
    const Scene s = load_gltf(entry.path());
    expect_consistent(s);
    ASSERT_EQ(s.images.size(), 1u);
    EXPECT_GT(s.images[0].width, 0u);
    EXPECT_TRUE(s.materials[0].double_sided);
    ASSERT_EQ(s.samplers.size(), 1u);
    EXPECT_TRUE(s.samplers[0].mipmaps);  // minFilter LINEAR_MIPMAP_LINEAR
    EXPECT_EQ(s.samplers[0].min, Filter::Linear);
    EXPECT_EQ(s.samplers[0].mip, Filter::Linear);
    // The identity KHR_texture_transform must not be reported.
    EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  }
}

// ---- the shared pool: every model must load, or be refused for a named
// required extension. Never a crash.

std::vector<std::filesystem::path> shared_models() {
  std::vector<std::filesystem::path> out;
  if (!std::filesystem::is_directory(k_shared_assets)) return out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(k_shared_assets)) {
    const auto ext = e.path().extension();
    if (e.is_regular_file() && (ext == ".glb" || ext == ".gltf")) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(LoaderModels, EverySharedModelLoadsOrNamesItsRequiredExtension) {
  const auto models = shared_models();
  if (models.empty()) GTEST_SKIP() << "no shared model pool at " << k_shared_assets;
  int loaded = 0, refused = 0;
  for (const auto& path : models) {
    SCOPED_TRACE(path.string());
    try {
      const Scene s = load_gltf(path);
      expect_consistent(s);
      EXPECT_GE(s.draws.size(), 1u);
      ++loaded;
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("requires the glTF extension"), std::string::npos) << e.what();
      ++refused;
    }
  }
  std::printf("shared pool: %d loaded, %d refused for required extensions\n", loaded, refused);
  EXPECT_GT(loaded, 0);
}

TEST(LoaderModels, SharedClearCoatCarPaintIsRefusedNamingExtensions) {
  const auto path = k_shared_assets / "ClearCoatCarPaint/glTF-Binary/ClearCoatCarPaint.glb";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  expect_scene_error(path, {path.string(), "KHR_texture_transform", "KHR_materials_clearcoat"});
}

TEST(LoaderModels, SharedNegativeScaleTestFlipsWinding) {
  const auto path = k_shared_assets / "NegativeScaleTest/glTF-Binary/NegativeScaleTest.glb";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  const Scene s = load_gltf(path);
  const auto flipped = std::count_if(s.draws.begin(), s.draws.end(), [](const Draw& d) { return d.flips_winding; });
  EXPECT_GT(flipped, 0);
  EXPECT_LT(static_cast<std::size_t>(flipped), s.draws.size());
  for (const Draw& d : s.draws) EXPECT_EQ(d.flips_winding, glm::determinant(glm::mat3(d.world)) < 0);
}

TEST(LoaderModels, SharedCamerasHaveWorldTransforms) {
  const auto path = k_shared_assets / "Cameras/glTF/Cameras.gltf";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  const Scene s = load_gltf(path);
  ASSERT_EQ(s.cameras.size(), 2u);
  EXPECT_FALSE(s.cameras[0].orthographic);
  EXPECT_NEAR(s.cameras[0].yfov, 0.7f, 1e-6f);
  EXPECT_NEAR(s.cameras[0].aspect, 1.0f, 1e-6f);
  EXPECT_NEAR(s.cameras[0].zfar, 100.0f, 1e-4f);
  EXPECT_TRUE(s.cameras[1].orthographic);
  expect_near(glm::vec3(s.cameras[0].world[3]), glm::vec3(0.5f, 0.5f, 3.0f), 1e-6f);
  // The mesh has no material: the default one is appended.
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].name, "default");
  // ...and no normals: flat ones are generated, one vertex per corner.
  EXPECT_EQ(s.vertices.size(), 6u);
  for (const Vertex& v : s.vertices) EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
  // The perspective camera sees the whole scene.
  const ViewSetup view = camera_view(s.cameras[0], 1.0f);
  const glm::vec4 c = view.projection * view.view * glm::vec4(s.bounds.center(), 1);
  EXPECT_LT(std::abs(c.x / c.w), 1.0f);
  EXPECT_LT(std::abs(c.y / c.w), 1.0f);
}

TEST(LoaderModels, SharedTextureSettingsSamplers) {
  const auto path = k_shared_assets / "TextureSettingsTest/glTF-Binary/TextureSettingsTest.glb";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  const Scene s = load_gltf(path);
  bool clamp = false, mirror = false;
  for (const SamplerDesc& d : s.samplers) {
    clamp |= d.wrap_u == Wrap::ClampToEdge || d.wrap_v == Wrap::ClampToEdge;
    mirror |= d.wrap_u == Wrap::MirroredRepeat || d.wrap_v == Wrap::MirroredRepeat;
  }
  EXPECT_TRUE(clamp);
  EXPECT_TRUE(mirror);
}

TEST(LoaderModels, SharedAlphaBlendModeTestNeedsTransparency) {
  const auto path = k_shared_assets / "AlphaBlendModeTest/glTF-Binary/AlphaBlendModeTest.glb";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  const Scene s = load_gltf(path);
  EXPECT_TRUE(s.has_blend_materials());
  int mask = 0;
  for (const Material& m : s.materials) mask += m.alpha_mode == AlphaMode::Mask;
  EXPECT_EQ(mask, 3);
}

TEST(LoaderModels, SharedEmissiveStrength) {
  const auto path = k_shared_assets / "EmissiveStrengthTest/glTF-Binary/EmissiveStrengthTest.glb";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  const Scene s = load_gltf(path);
  const auto strongest = std::max_element(s.materials.begin(), s.materials.end(),
                                          [](const Material& a, const Material& b) { return a.emissive_strength < b.emissive_strength; });
  EXPECT_GT(strongest->emissive_strength, 1.0f);
}

}  // namespace
