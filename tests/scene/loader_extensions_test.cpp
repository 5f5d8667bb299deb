// The loader's glTF extensions and vertex attributes added for complete
// materials: KHR_texture_transform, KHR_materials_unlit,
// KHR_materials_transmission (as BLEND), EXT_mesh_gpu_instancing,
// TEXCOORD_1 and generated tangents.
#include "engine/scene/tangents.hpp"
#include "test_support.hpp"

namespace {

using namespace skyglass::scene;
using namespace skyglass::scene::test;
using nlohmann::json;

class LoaderExtensions : public ::testing::Test {
 protected:
  Scene load(GltfBuilder& b) { return load_gltf(b.write(dir_ / "scene.gltf")); }
  ScratchDir dir_;
};

// A 1x1 PNG-less texture is enough for TextureRef parsing: use a data-URI image.
void add_texture(GltfBuilder& b) {
  // 1x1 white PNG.
  static const std::vector<uint8_t> png = {
      0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A, 0x00, 0x00, 0x00, 0x0D, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00,
      0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x06, 0x00, 0x00, 0x00, 0x1F, 0x15, 0xC4, 0x89, 0x00, 0x00, 0x00,
      0x0D, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9C, 0x63, 0xF8, 0xFF, 0xFF, 0xFF, 0x7F, 0x00, 0x09, 0xFB, 0x03, 0xFD,
      0x05, 0x43, 0x45, 0xCA, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4E, 0x44, 0xAE, 0x42, 0x60, 0x82};
  b.doc["images"] = {{{"uri", "data:image/png;base64," + base64(png)}}};
  b.doc["textures"] = {{{"source", 0}}};
}

TEST_F(LoaderExtensions, TextureTransformUnlitAndTexcoord1) {
  GltfBuilder b = triangle();
  add_texture(b);
  const int uv1 = b.add_accessor(b.add_view(std::vector<float>{0, 0, 1, 0, 0, 1}), k_float, 3, "VEC2");
  b.doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_1"] = uv1;
  b.doc["meshes"][0]["primitives"][0]["material"] = 0;
  b.doc["extensionsUsed"] = {"KHR_texture_transform", "KHR_materials_unlit"};
  b.doc["extensionsRequired"] = {"KHR_texture_transform"};
  b.doc["materials"] = {{{"pbrMetallicRoughness",
                          {{"baseColorTexture",
                            {{"index", 0},
                             {"extensions",
                              {{"KHR_texture_transform",
                                {{"offset", {0.5, 0.25}}, {"rotation", 1.5707963}, {"scale", {2, 3}}, {"texCoord", 1}}}}}}}}},
                         {"extensions", {{"KHR_materials_unlit", json::object()}}}}};
  const Scene s = load(b);
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  const Material& m = s.materials[0];
  EXPECT_TRUE(m.unlit);
  const TextureRef& t = m.base_color_texture;
  EXPECT_EQ(t.texcoord, 1u);
  glm::vec3 r0, r1;
  t.transform_rows(r0, r1);
  // uv (1, 0): scale -> (2, 0), rotate 90 deg -> (0, -2) in the extension's
  // convention (x' = c x + s y, y' = -s x + c y), offset -> (0.5, -1.75).
  EXPECT_NEAR(glm::dot(r0, glm::vec3(1, 0, 1)), 0.5f, 1e-5f);
  EXPECT_NEAR(glm::dot(r1, glm::vec3(1, 0, 1)), -1.75f, 1e-5f);
  EXPECT_EQ(s.vertices[1].uv1, glm::vec2(1, 0));
}

TEST_F(LoaderExtensions, TransmissionBecomesBlendWithAlphaOneMinusTransmission) {
  GltfBuilder b = triangle();
  b.doc["meshes"][0]["primitives"][0]["material"] = 0;
  b.doc["extensionsUsed"] = {"KHR_materials_transmission"};
  b.doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 0.2}}}},
                         {"extensions", {{"KHR_materials_transmission", {{"transmissionFactor", 0.75}}}}}}};
  const Scene s = load(b);
  const Material& m = s.materials[0];
  EXPECT_EQ(m.alpha_mode, AlphaMode::Blend);
  EXPECT_NEAR(m.transmission, 0.75f, 1e-6f);
  EXPECT_NEAR(m.base_color_factor.a, 0.25f, 1e-6f);  // OPAQUE ignores the factor's 0.2
  EXPECT_TRUE(s.has_blend_materials());
}

TEST_F(LoaderExtensions, GpuInstancingExpandsIntoDraws) {
  GltfBuilder b = triangle();
  const int t = b.add_accessor(b.add_view(std::vector<float>{0, 0, 0, 10, 0, 0, 0, 10, 0}), k_float, 3, "VEC3");
  const int sc = b.add_accessor(b.add_view(std::vector<float>{1, 1, 1, 2, 2, 2, -1, 1, 1}), k_float, 3, "VEC3");
  b.doc["extensionsUsed"] = {"EXT_mesh_gpu_instancing"};
  b.doc["nodes"][0]["translation"] = {0, 0, 5};
  b.doc["nodes"][0]["extensions"] = {{"EXT_mesh_gpu_instancing", {{"attributes", {{"TRANSLATION", t}, {"SCALE", sc}}}}}};
  const Scene s = load(b);
  ASSERT_EQ(s.draws.size(), 3u);
  const glm::vec4 p = s.draws[1].world * glm::vec4(1, 0, 0, 1);  // node * (T(10,0,0) * S(2))
  EXPECT_NEAR(p.x, 12.0f, 1e-5f);
  EXPECT_NEAR(p.z, 5.0f, 1e-5f);
  EXPECT_FALSE(s.draws[1].flips_winding);
  EXPECT_TRUE(s.draws[2].flips_winding);

  b.doc["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]["SCALE"] = 99;
  expect_scene_error(b.write(dir_ / "bad.gltf"), {"EXT_mesh_gpu_instancing SCALE"});
}

// TwoSidedPlane stores MikkTSpace tangents for its normal map. (AlphaBlendModeTest
// also stores tangents, with w = +1 everywhere, which disagrees with MikkTSpace
// on its mirrored UVs; they are unused except by its floor, so it is not compared.)
TEST_F(LoaderExtensions, GeneratedTangentsMatchTheFilesOwn) {
  for (const char* file : {"TwoSidedPlane/glTF/TwoSidedPlane.gltf"}) {
    SCOPED_TRACE(file);
    const Scene s = load_gltf(k_assets / file);
    int compared = 0, agree = 0;
    for (const Primitive& p : s.primitives) {
      std::vector<Vertex> v(s.vertices.begin() + p.vertex_offset, s.vertices.begin() + p.vertex_offset + p.vertex_count);
      std::vector<uint32_t> idx(s.indices.begin() + p.first_index, s.indices.begin() + p.first_index + p.index_count);
      std::vector<Vertex> generated = v;
      generate_tangents(generated, idx, 0);
      for (size_t i = 0; i < v.size(); ++i) {
        ++compared;
        agree += glm::dot(glm::vec3(v[i].tangent), glm::vec3(generated[i].tangent)) > 0.9f &&
                 v[i].tangent.w == generated[i].tangent.w;
      }
    }
    ASSERT_GT(compared, 0);
    EXPECT_GE(agree, compared * 9 / 10) << agree << " of " << compared;
  }
}

TEST_F(LoaderExtensions, MissingTangentsAreGeneratedPerpendicularToTheNormal) {
  const Scene s = load_gltf(k_assets / "BoxTextured/glTF-Binary/BoxTextured.glb");
  for (const Vertex& v : s.vertices) {
    EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-4f);
    EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-4f);
    EXPECT_EQ(std::abs(v.tangent.w), 1.0f);
  }
}

}  // namespace
