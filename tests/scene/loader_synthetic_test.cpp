// The loader's handling of glTF features, each on the smallest file that
// shows it (written by the test, so the expected numbers are obvious).
#include "test_support.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace {

using namespace skyglass::scene;
using namespace skyglass::scene::test;
using nlohmann::json;

class LoaderSynthetic : public ::testing::Test {
 protected:
  Scene load(GltfBuilder& b) { return load_gltf(b.write(dir_ / "scene.gltf")); }
  ScratchDir dir_;
};

TEST_F(LoaderSynthetic, TriangleDefaults) {
  GltfBuilder b = triangle();
  const Scene s = load(b);
  ASSERT_EQ(s.draws.size(), 1u);
  ASSERT_EQ(s.primitives.size(), 1u);
  EXPECT_EQ(s.primitives[0].index_count, 3u);
  // No material: the spec's default material is appended.
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].base_color_factor, glm::vec4(1));
  EXPECT_EQ(s.materials[0].metallic_factor, 1.0f);
  EXPECT_EQ(s.materials[0].alpha_mode, AlphaMode::Opaque);
  // No NORMAL: a flat normal facing +Z (counter-clockwise in the XY plane).
  for (const Vertex& v : s.vertices) EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
  // No TEXCOORD_0: zeros.
  for (const Vertex& v : s.vertices) EXPECT_EQ(v.uv, glm::vec2(0));
  EXPECT_EQ(s.source, (dir_ / "scene.gltf").string());
}

TEST_F(LoaderSynthetic, NegativeScaleFlipsWinding) {
  GltfBuilder b = triangle();
  b.doc["nodes"] = {{{"mesh", 0}}, {{"mesh", 0}, {"scale", {-1, 1, 1}}}, {{"mesh", 0}, {"scale", {-1, -1, 1}}}};
  b.doc["scenes"][0]["nodes"] = {0, 1, 2};
  const Scene s = load(b);
  ASSERT_EQ(s.draws.size(), 3u);
  EXPECT_FALSE(s.draws[0].flips_winding);
  EXPECT_TRUE(s.draws[1].flips_winding);
  EXPECT_FALSE(s.draws[2].flips_winding);  // two mirrors make a rotation
  // One mesh instanced three times: the geometry is stored once.
  EXPECT_EQ(s.primitives.size(), 1u);
  EXPECT_NEAR(s.bounds.min.x, -1.0f, 1e-6f);
}

TEST_F(LoaderSynthetic, NodeHierarchyComposesTrsAndMatrix) {
  GltfBuilder b = triangle();
  // Parent: translate +10 X via a matrix. Child: rotate 90 deg about Z, scale 2.
  b.doc["nodes"] = {{{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 10, 0, 0, 1}}, {"children", {1}}},
                    {{"mesh", 0}, {"rotation", {0, 0, 0.70710678, 0.70710678}}, {"scale", {2, 2, 2}}}};
  const Scene s = load(b);
  ASSERT_EQ(s.draws.size(), 1u);
  // Vertex (1,0,0) -> scaled (2,0,0) -> rotated (0,2,0) -> translated (10,2,0).
  const glm::vec4 p = s.draws[0].world * glm::vec4(1, 0, 0, 1);
  EXPECT_NEAR(p.x, 10.0f, 1e-5f);
  EXPECT_NEAR(p.y, 2.0f, 1e-5f);
  EXPECT_NEAR(s.bounds.max.x, 10.0f, 1e-5f);
  EXPECT_NEAR(s.bounds.min.x, 8.0f, 1e-5f);
}

TEST_F(LoaderSynthetic, NoSceneUsesAllRootNodes) {
  GltfBuilder b = triangle();
  b.doc.erase("scene");
  b.doc.erase("scenes");
  b.doc["nodes"] = {{{"mesh", 0}, {"children", {1}}}, {{"mesh", 0}}, {{"mesh", 0}}};
  const Scene s = load(b);
  EXPECT_EQ(s.draws.size(), 3u);  // roots 0 and 2, plus 1 as the child of 0
}

TEST_F(LoaderSynthetic, DefaultSceneIsChosen) {
  GltfBuilder b = triangle();
  b.doc["nodes"] = {{{"mesh", 0}}, {{"mesh", 0}, {"translation", {5, 0, 0}}}};
  b.doc["scenes"] = {{{"nodes", {0}}}, {{"nodes", {1}}}};
  b.doc["scene"] = 1;
  const Scene s = load(b);
  ASSERT_EQ(s.draws.size(), 1u);
  EXPECT_NEAR(s.bounds.min.x, 5.0f, 1e-6f);
}

TEST_F(LoaderSynthetic, IndexTypesAndNonIndexed) {
  for (int type : {k_u8, k_u16, k_u32, -1}) {
    SCOPED_TRACE(type);
    GltfBuilder b = triangle();
    auto& prim = b.doc["meshes"][0]["primitives"][0];
    if (type == k_u8) prim["indices"] = b.add_accessor(b.add_view(std::vector<uint8_t>{2, 1, 0, 0}), k_u8, 3, "SCALAR");
    if (type == k_u32) prim["indices"] = b.add_accessor(b.add_view(std::vector<uint32_t>{2, 1, 0}), k_u32, 3, "SCALAR");
    if (type == -1) prim.erase("indices");
    const Scene s = load(b);
    ASSERT_EQ(s.indices.size(), 3u);
    // Without NORMAL the corners are unshared (flat normals), so compare the
    // corner positions in index order rather than the index values.
    const bool reversed = type == k_u8 || type == k_u32;
    EXPECT_EQ(s.vertices[s.indices[0]].position, reversed ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 0));
    EXPECT_EQ(s.vertices[s.indices[2]].position, reversed ? glm::vec3(0, 0, 0) : glm::vec3(0, 1, 0));
    // Reversed winding: the flat normal faces -Z.
    EXPECT_EQ(s.vertices[0].normal, reversed ? glm::vec3(0, 0, -1) : glm::vec3(0, 0, 1));
  }
}

TEST_F(LoaderSynthetic, InterleavedStrideAndNormalizedUvs) {
  GltfBuilder b = triangle();
  // Interleaved position + normal, 24-byte stride.
  const std::vector<float> interleaved = {0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1};
  const int view = b.add_view(interleaved, 24);
  const int pos = b.add_accessor(view, k_float, 3, "VEC3");
  const int nrm = b.add_accessor(view, k_float, 3, "VEC3", 12);
  const int uv = b.add_accessor(b.add_view(std::vector<uint16_t>{0, 65535, 32768, 0, 65535, 65535}), k_u16, 3, "VEC2",
                                0, true);
  b.doc["meshes"][0]["primitives"][0]["attributes"] = {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}};
  const Scene s = load(b);
  ASSERT_EQ(s.vertices.size(), 3u);
  EXPECT_EQ(s.vertices[1].position, glm::vec3(1, 0, 0));
  EXPECT_EQ(s.vertices[2].position, glm::vec3(0, 1, 0));
  EXPECT_EQ(s.vertices[1].normal, glm::vec3(0, 0, 1));
  EXPECT_FLOAT_EQ(s.vertices[0].uv.y, 1.0f);
  EXPECT_NEAR(s.vertices[1].uv.x, 0.5f, 1e-4f);
}

TEST_F(LoaderSynthetic, SignedNormalizedClampsToMinusOne) {
  GltfBuilder b = triangle();
  const int uv = b.add_accessor(b.add_view(std::vector<int8_t>{-128, 127, -127, 0, 0, 0}), k_i8, 3, "VEC2", 0, true);
  b.doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = uv;
  const Scene s = load(b);
  EXPECT_FLOAT_EQ(s.vertices[0].uv.x, -1.0f);
  EXPECT_FLOAT_EQ(s.vertices[0].uv.y, 1.0f);
}

TEST_F(LoaderSynthetic, SparseAccessorOverridesValues) {
  GltfBuilder b = triangle();
  const int idx_view = b.add_view(std::vector<uint16_t>{2, 0});
  const int val_view = b.add_view(std::vector<float>{0, 3, 0});
  b.doc["accessors"][0]["sparse"] = {
      {"count", 1}, {"indices", {{"bufferView", idx_view}, {"componentType", k_u16}}}, {"values", {{"bufferView", val_view}}}};
  b.doc["accessors"][0]["max"] = {1, 3, 0};
  const Scene s = load(b);
  EXPECT_EQ(s.vertices[2].position, glm::vec3(0, 3, 0));
  EXPECT_NEAR(s.bounds.max.y, 3.0f, 1e-6f);
}

TEST_F(LoaderSynthetic, SparseIndexOutOfRangeIsRefused) {
  GltfBuilder b = triangle();
  const int idx_view = b.add_view(std::vector<uint16_t>{9, 0});
  const int val_view = b.add_view(std::vector<float>{0, 3, 0});
  b.doc["accessors"][0]["sparse"] = {
      {"count", 1}, {"indices", {{"bufferView", idx_view}, {"componentType", k_u16}}}, {"values", {{"bufferView", val_view}}}};
  expect_scene_error(b.write(dir_ / "sparse.gltf"), {"sparse index 9"});
}

TEST_F(LoaderSynthetic, MultiplePrimitivesAndSkippedModes) {
  GltfBuilder b = triangle();
  json prim = b.doc["meshes"][0]["primitives"][0];
  json points = prim;
  points["mode"] = 0;
  b.doc["meshes"][0]["primitives"] = {prim, points, prim};
  b.doc["materials"] = {{{"name", "a"}}};
  b.doc["meshes"][0]["primitives"][2]["material"] = 0;
  const Scene s = load(b);
  EXPECT_EQ(s.primitives.size(), 2u);
  EXPECT_EQ(s.draws.size(), 2u);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("POINTS"), std::string::npos);
  // Primitive 0 has no material -> the appended default; primitive 2 -> "a".
  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.materials[s.primitives[0].material].name, "default");
  EXPECT_EQ(s.materials[s.primitives[1].material].name, "a");
  EXPECT_EQ(s.primitives[1].first_index, 3u);
  EXPECT_EQ(s.primitives[1].vertex_offset, static_cast<int32_t>(s.primitives[0].vertex_count));
}

TEST_F(LoaderSynthetic, MaterialFields) {
  GltfBuilder b = triangle();
  b.doc["materials"] = {{{"name", "glass"},
                         {"pbrMetallicRoughness", {{"baseColorFactor", {0.1, 0.2, 0.3, 0.4}}, {"metallicFactor", 0.25}, {"roughnessFactor", 0.75}}},
                         {"emissiveFactor", {1, 0.5, 0}},
                         {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 8}}}}},
                         {"alphaMode", "MASK"},
                         {"alphaCutoff", 0.3},
                         {"doubleSided", true}},
                        {{"alphaMode", "BLEND"}}};
  b.doc["meshes"][0]["primitives"][0]["material"] = 0;
  {
    const Scene s = load(b);
    const Material& m = s.materials[0];
    EXPECT_EQ(m.name, "glass");
    EXPECT_NEAR(m.base_color_factor.a, 0.4f, 1e-6f);
    EXPECT_NEAR(m.metallic_factor, 0.25f, 1e-6f);
    EXPECT_NEAR(m.roughness_factor, 0.75f, 1e-6f);
    EXPECT_EQ(m.emissive_factor, glm::vec3(1, 0.5f, 0));
    EXPECT_EQ(m.emissive_strength, 8.0f);
    EXPECT_EQ(m.alpha_mode, AlphaMode::Mask);
    EXPECT_NEAR(m.alpha_cutoff, 0.3f, 1e-6f);
    EXPECT_TRUE(m.double_sided);
    EXPECT_FALSE(s.has_blend_materials());  // the BLEND material is not drawn
    EXPECT_EQ(s.materials[1].alpha_mode, AlphaMode::Blend);
  }
  b.doc["meshes"][0]["primitives"][0]["material"] = 1;
  EXPECT_TRUE(load(b).has_blend_materials());
}

TEST_F(LoaderSynthetic, SamplerModes) {
  GltfBuilder b = triangle();
  b.doc["samplers"] = {json::object(),
                       {{"magFilter", 9728}, {"minFilter", 9728}, {"wrapS", 33071}, {"wrapT", 33648}},
                       {{"magFilter", 9729}, {"minFilter", 9985}},
                       {{"minFilter", 9986}}};
  const Scene s = load(b);
  ASSERT_EQ(s.samplers.size(), 4u);
  EXPECT_EQ(s.samplers[0].min, Filter::Linear);
  EXPECT_TRUE(s.samplers[0].mipmaps);
  EXPECT_EQ(s.samplers[0].wrap_u, Wrap::Repeat);
  EXPECT_EQ(s.samplers[1].mag, Filter::Nearest);
  EXPECT_EQ(s.samplers[1].min, Filter::Nearest);
  EXPECT_FALSE(s.samplers[1].mipmaps);
  EXPECT_EQ(s.samplers[1].wrap_u, Wrap::ClampToEdge);
  EXPECT_EQ(s.samplers[1].wrap_v, Wrap::MirroredRepeat);
  EXPECT_EQ(s.samplers[2].min, Filter::Linear);
  EXPECT_EQ(s.samplers[2].mip, Filter::Nearest);
  EXPECT_EQ(s.samplers[3].min, Filter::Nearest);
  EXPECT_EQ(s.samplers[3].mip, Filter::Linear);
}

TEST_F(LoaderSynthetic, CamerasGetTheirNodesWorldTransform) {
  GltfBuilder b = triangle();
  b.doc["cameras"] = {{{"type", "perspective"}, {"name", "front"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.05}}}},
                      {{"type", "orthographic"}, {"orthographic", {{"xmag", 2}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 50}}}}};
  b.doc["nodes"] = {{{"mesh", 0}},
                    {{"translation", {0, 0, 5}}, {"children", {2}}},
                    {{"camera", 0}, {"translation", {0, 1, 0}}},
                    {{"camera", 1}}};
  b.doc["scenes"][0]["nodes"] = {0, 1, 3};
  const Scene s = load(b);
  ASSERT_EQ(s.cameras.size(), 2u);
  EXPECT_EQ(s.cameras[0].name, "front");
  EXPECT_EQ(glm::vec3(s.cameras[0].world[3]), glm::vec3(0, 1, 5));
  EXPECT_FLOAT_EQ(s.cameras[0].yfov, 0.5f);
  EXPECT_EQ(s.cameras[0].aspect, 0.0f);
  EXPECT_EQ(s.cameras[0].zfar, 0.0f);  // infinite
  EXPECT_TRUE(s.cameras[1].orthographic);
  EXPECT_EQ(s.cameras[1].xmag, 2.0f);
  EXPECT_EQ(s.cameras[1].zfar, 50.0f);
  // The triangle at z = 0 is in front of the camera at z = 5 looking down -Z.
  const ViewSetup v = camera_view(s.cameras[0], 1.0f);
  const glm::vec4 c = v.projection * v.view * glm::vec4(0.2f, 0.9f, 0, 1);
  EXPECT_GT(c.w, 0.0f);
  EXPECT_GT(c.z / c.w, 0.0f);
  EXPECT_LT(c.z / c.w, 1.0f);
}

TEST_F(LoaderSynthetic, IncompleteTriangleIsDroppedWithWarning) {
  GltfBuilder b = triangle();
  b.doc["accessors"][1]["count"] = 4;
  const Scene s = load(b);
  EXPECT_EQ(s.indices.size(), 3u);
  EXPECT_EQ(s.warnings.size(), 1u);
}

}  // namespace
