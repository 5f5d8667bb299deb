// The atmospheric lighting as two draws split by the depth test
// (passes/atmospheric_lighting_node.cpp, docs/lighting-cost.md): the G-buffer depth
// is the draws' read-only depth attachment, the background draw shades the pixels
// where nothing was drawn and the surface draw the others. Checked against the one
// draw that shades every pixel (FrameSettings::split_lighting = false) on
// frames with no background, with only background and with both (sky, the planet's
// ground beyond the scene, near and far surfaces), on both sky paths: the images
// must be bit-identical. And through the compiler: the pass declares the depth
// read-only as attachment and as texture, and gets one barrier into the layout both share.
#include "atmosphere_render_support.hpp"
#include "engine/renderer/renderer.hpp"
#include "outdoor_scene.hpp"
#include "passes/atmospheric_lighting_node.hpp"
#include "rendergraph/compiled_graph.hpp"
#include "tests/support/vulkan_test.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>

namespace skyglass {
namespace {

using test::look;

struct Shot {
  const char* name;
  glm::vec3 eye;
  float pitch;
  enum Kind { NoBackground, OnlyBackground, Mixed } kind;
};
// Inside a closed box; straight up from the street; from 3 km up, looking a little
// down: sky, the planet's ground beyond the 20 km ground quad (background pixels whose
// ray reaches the ground), the quad and the wall.
constexpr Shot k_shots[] = {
    {"inside the box", {0.0f, 1.5f, 0.0f}, 5.0f, Shot::NoBackground},
    {"up at the sky", {0.0f, 1.5f, 20.0f}, 75.0f, Shot::OnlyBackground},
    {"from 3 km up", {0.0f, 3000.0f, 2000.0f}, -6.0f, Shot::Mixed},
};

size_t background_pixels(const renderer::Frame& f) {
  return size_t(std::count_if(f.distance.begin(), f.distance.end(), [](float d) { return std::isinf(d); }));
}

class LightingSplitTest : public test::VulkanTest, public ::testing::WithParamInterface<skyglass::SkyPath> {
 protected:
  void SetUp() override {
    test::VulkanTest::SetUp();
    renderer_ = std::make_unique<renderer::Renderer>(ctx());
    scene::Scene s = test::outdoor_scene(20000.0f, {{200.0f, 40.0f, 20.0f, glm::vec3(0.6f, 0.3f, 0.1f)}});
    test::add_closed_box(s, glm::vec3(-4.0f, 0.001f, -4.0f), glm::vec3(4.0f, 4.0f, 4.0f), glm::vec3(0.5f));
    renderer_->load_scene(s);
    settings_ = test::atmosphere_settings(64, 36);
    settings_.sky_path = GetParam();
  }
  void TearDown() override {
    renderer_.reset();
    test::VulkanTest::TearDown();
  }
  renderer::Frame render(const Shot& s, bool split) {
    renderer::FrameSettings settings = settings_;
    settings.split_lighting = split;
    return renderer_->render(look(s.eye, s.pitch, 0.0f, 70.0f, 16.0f / 9.0f), settings);
  }

  std::unique_ptr<renderer::Renderer> renderer_;
  renderer::FrameSettings settings_;
};

TEST_P(LightingSplitTest, TwoDrawsGiveTheImageOfOne) {
  for (const Shot& s : k_shots) {
    SCOPED_TRACE(s.name);
    const renderer::Frame one = render(s, false);
    const renderer::Frame two = render(s, true);
    EXPECT_EQ(two.fast_sky, GetParam() == skyglass::SkyPath::Fast);
    const size_t background = background_pixels(two);
    const size_t pixels = size_t(two.width) * two.height;
    switch (s.kind) {
      case Shot::NoBackground:
        EXPECT_EQ(background, 0u) << "the shot is not framed as intended";
        break;
      case Shot::OnlyBackground:
        EXPECT_EQ(background, pixels) << "the shot is not framed as intended";
        break;
      case Shot::Mixed:
        EXPECT_GT(background, pixels / 10) << "the shot is not framed as intended";
        EXPECT_LT(background, pixels - pixels / 10) << "the shot is not framed as intended";
        break;
    }
    // Every value equal (== on floats: +inf distances compare equal, a NaN never does).
    ASSERT_EQ(two.radiance.size(), one.radiance.size());
    size_t differing = 0;
    for (size_t i = 0; i < one.radiance.size(); ++i) differing += two.radiance[i] != one.radiance[i];
    EXPECT_EQ(differing, 0u) << "radiance values differ between the split and the single draw";
    EXPECT_EQ(two.distance, one.distance);
  }
}

// The mixed shot's background holds both ray families, so the background draw's
// shader still tells them apart per pixel: rays above the horizon (sky) and rays
// below it that miss the scene's ground quad (the planet's ground). From 3 km the
// horizon dips 1.76 degrees; the middle column's pixel rows give their elevation.
TEST_P(LightingSplitTest, TheMixedShotShowsSkyAndFarGround) {
  const Shot& s = k_shots[2];
  const renderer::Frame f = render(s, true);
  const uint32_t x = f.width / 2;
  bool sky = false, far_ground = false;
  for (uint32_t y = 0; y < f.height; ++y) {
    if (!std::isinf(f.distance[size_t(y) * f.width + x])) continue;
    const double ndc_y = 1.0 - 2.0 * (y + 0.5) / f.height;
    const double elevation = s.pitch + glm::degrees(std::atan(ndc_y * std::tan(glm::radians(35.0))));
    sky = sky || elevation > 0.0;
    far_ground = far_ground || elevation < -2.5;
  }
  EXPECT_TRUE(sky);
  EXPECT_TRUE(far_ground) << "no background pixel below the horizon: the shot misses the far ground";
}

INSTANTIATE_TEST_SUITE_P(SkyPaths, LightingSplitTest,
                         ::testing::Values(skyglass::SkyPath::Full, skyglass::SkyPath::Fast),
                         [](const auto& param) { return param.param == skyglass::SkyPath::Full ? "Full" : "Fast"; });

// The pass's declaration through the compiler, with the G-buffer faked by a pass that
// writes its targets and a consumer that keeps the lighting from being culled.
class LightingSplitGraphTest : public test::VulkanTest {
 protected:
  struct NoData {};
  rg::CompiledGraph compile(rg::RenderGraph& g, bool split) {
    using passes::GbufferNode;
    passes::GbufferOutputs gb;
    g.add_pass<NoData>(
        "gbuffer", rg::PassType::Graphics,
        [&](rg::PassBuilder& b, NoData&) {
          const auto target = [&](const char* name, VkFormat format, rg::Access access) {
            return b.write(b.create_image(name, rg::ImageDesc{16, 9, 1, 1, 1, format}), access);
          };
          gb.depth = target("gbuffer.depth", GbufferNode::k_depth_format, rg::Access::DepthAttachmentWrite);
          gb.albedo = target("gbuffer.albedo", GbufferNode::k_albedo_format, rg::Access::ColorAttachmentWrite);
          gb.normal = target("gbuffer.normal", GbufferNode::k_normal_format, rg::Access::ColorAttachmentWrite);
          gb.material = target("gbuffer.material", GbufferNode::k_material_format, rg::Access::ColorAttachmentWrite);
          gb.emissive = target("gbuffer.emissive", GbufferNode::k_emissive_format, rg::Access::ColorAttachmentWrite);
        },
        [](const NoData&, rg::PassContext&) {});
    const auto buffer = [&](const char* name) { return g.import_buffer(name, rg::BufferDesc{256}, {}); };
    const auto lut = [&](const char* name, uint32_t depth) {
      return g.persistent_image(rg::PersistentId(name),
                                rg::ImageDesc{8, 8, depth, 1, 1, VK_FORMAT_R32G32B32A32_SFLOAT});
    };
    passes::LightingEnvironment env;
    env.atmosphere = true;
    env.uniforms = buffer("lighting");
    env.luts.uniforms = buffer("atmosphere.uniforms");
    env.luts.transmittance = lut("transmittance", 1);
    env.luts.scattering = lut("scattering", 8);
    env.luts.single_mie = lut("single_mie", 8);
    env.luts.irradiance = lut("irradiance", 1);
    env.shadow.uniforms = buffer("shadow");
    env.shadow.map = g.import_image("shadow.none", rg::ImageDesc{1, 1, 1, 1, 1, VK_FORMAT_D32_SFLOAT}, {});
    const passes::FrameImages out = pass_->add(g, gb, buffer("camera"), env, 16, 9, split);
    g.add_pass<NoData>(
        "consumer", rg::PassType::Graphics,
        [&](rg::PassBuilder& b, NoData&) {
          b.read(out.radiance, rg::Access::Sampled);
          b.read(out.distance, rg::Access::Sampled);
          b.set_side_effect();
        },
        [](const NoData&, rg::PassContext&) {});
    rg::CompileResult r = rg::compile(g, {});
    EXPECT_TRUE(r.ok()) << r.error_text();
    return r.ok() ? std::move(*r.graph) : rg::CompiledGraph{};
  }
  /// The barrier before the lighting pass on the G-buffer depth.
  static const rg::Barrier* depth_barrier(const rg::RenderGraph& g, const rg::CompiledGraph& c) {
    const uint32_t lighting = g.find_pass("lighting"), depth = g.find_resource("gbuffer.depth");
    for (const rg::CompiledPass& p : c.order)
      if (p.pass == lighting)
        for (const rg::Barrier& b : p.barriers)
          if (b.resource == depth) return &b;
    return nullptr;
  }
  void SetUp() override {
    test::VulkanTest::SetUp();
    pass_ = std::make_unique<passes::AtmosphericLightingNode>(ctx());
  }
  void TearDown() override {
    pass_.reset();
    test::VulkanTest::TearDown();
  }
  std::unique_ptr<passes::AtmosphericLightingNode> pass_;
};

constexpr VkPipelineStageFlags2 k_tests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkPipelineStageFlags2 k_fragment = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
const rg::ResourceState k_depth_written{k_tests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                                        VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL};

TEST_F(LightingSplitGraphTest, TheDepthIsTestedAndSampledReadOnlyInOneLayout) {
  rg::RenderGraph g;
  const rg::CompiledGraph c = compile(g, true);
  const uint32_t depth = g.find_resource("gbuffer.depth");
  const rg::PassNode& lighting = g.passes()[g.find_pass("lighting")];
  const auto declared = [&](rg::Access a) {
    return std::any_of(lighting.accesses.begin(), lighting.accesses.end(),
                       [&](const rg::AccessRecord& r) { return r.resource == depth && r.access == a && !r.write; });
  };
  EXPECT_TRUE(declared(rg::Access::DepthAttachmentRead));
  EXPECT_TRUE(declared(rg::Access::Sampled));
  const rg::Barrier* b = depth_barrier(g, c);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->src, k_depth_written);
  EXPECT_EQ(b->dst,
            (rg::ResourceState{k_tests | k_fragment,
                               VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                               VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL}));
  EXPECT_EQ(c.resources.at(depth).image_usage,
            VkImageUsageFlags(VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT));
}

TEST_F(LightingSplitGraphTest, TheSingleDrawOnlySamplesTheDepth) {
  rg::RenderGraph g;
  const rg::CompiledGraph c = compile(g, false);
  const rg::Barrier* b = depth_barrier(g, c);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->src, k_depth_written);
  EXPECT_EQ(b->dst, (rg::ResourceState{k_fragment, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                                       VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL}));
}

}  // namespace
}  // namespace skyglass
