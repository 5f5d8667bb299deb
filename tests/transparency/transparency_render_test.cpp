// Transparency techniques on lavapipe (validation + synchronization validation
// on): plane stacks against an fp64 CPU composite, determinism of the linked
// list, lossless overflow, the graph without BLEND draws, unlit and COLOR_0.
#include "plane_stack.hpp"

#include "engine/renderer/renderer.hpp"
#include "passes/transparency/list_transparency.hpp"
#include "tests/support/vulkan_test.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace skyglass::test {
namespace {

using skyglass::Transparency;

class TransparencyRender : public VulkanTest {};

// The matrix: N in {1, 2, 4, 8, 16, 64} x alpha in {0.05, 0.5, 0.95},
// saturated and HDR colours, shuffled draw order. Returns the worst error.
double worst_stack_error(renderer::Renderer& r, Transparency technique) {
  double worst = 0.0;
  for (uint32_t n : {1u, 2u, 4u, 8u, 16u, 64u})
    for (float alpha : {0.05f, 0.5f, 0.95f}) {
      const StackResult res = render_stack(r, test_layers(n, alpha), shuffled(n, n * 7 + 1), plain_settings(technique));
      EXPECT_EQ(res.frame.transparency.lost, 0u) << "N " << n;
      worst = std::max(worst, res.error);
      if (technique == Transparency::LinkedList || technique == Transparency::Reference) {
        EXPECT_LE(res.error, 1e-3) << passes::technique_name(technique) << " N " << n << " alpha " << alpha;
      }
    }
  return worst;
}

TEST_F(TransparencyRender, LinkedListAndReferenceMatchTheCpuCompositeWithin1e3) {
  for (Transparency t : {Transparency::LinkedList, Transparency::Reference}) {
    renderer::Renderer r(ctx());
    const double worst = worst_stack_error(r, t);
    std::printf("%s: worst relative error over the plane stacks %.3g\n", passes::technique_name(t).data(), worst);
  }
}

// Documented bounds (docs/transparency.md). Forward sorts per draw, and each
// plane is its own draw, so it is exact here; WBOIT is an approximation whose
// worst case (many alpha 0.95 layers of different colours) is large.
TEST_F(TransparencyRender, ForwardAndWboitErrorsStayBelowTheirDocumentedBounds) {
  renderer::Renderer forward(ctx());
  const double forward_error = worst_stack_error(forward, Transparency::Forward);
  renderer::Renderer wboit(ctx());
  const double wboit_error = worst_stack_error(wboit, Transparency::Wboit);
  std::printf("forward worst relative error %.3g, wboit %.3g\n", forward_error, wboit_error);
  EXPECT_LE(forward_error, 1e-5);
  // WBOIT's worst plane stack: an HDR (1e4) layer behind opaque-ish (alpha 0.95)
  // ones is averaged in instead of hidden; measured 168 x the pixel (docs/transparency.md).
  EXPECT_LE(wboit_error, 200.0);
  EXPECT_GT(wboit_error, 1e-3);  // it is an approximation: an exact result would mean WBOIT did not run
}

// Bit-identical output for any draw order and between runs, including coplanar quads.
TEST_F(TransparencyRender, LinkedListIsBitIdenticalOverDrawOrdersAndRuns) {
  std::vector<Layer> layers = test_layers(16, 0.5f);
  for (size_t i = 0; i < layers.size(); i += 4) layers[i + 1].distance_m = layers[i].distance_m;  // coplanar pairs
  renderer::Renderer r(ctx());
  const renderer::FrameSettings s = plain_settings(Transparency::LinkedList);
  const std::vector<float> first = render_stack(r, layers, shuffled(16, 1), s).frame.radiance;
  for (uint32_t seed = 2; seed <= 16; ++seed) {
    const std::vector<float> other = render_stack(r, layers, shuffled(16, seed), s).frame.radiance;
    ASSERT_EQ(other.size(), first.size());
    EXPECT_EQ(std::memcmp(other.data(), first.data(), first.size() * sizeof(float)), 0) << "permutation " << seed;
  }
  renderer::Renderer again(ctx());
  const std::vector<float> rerun = render_stack(again, layers, shuffled(16, 1), s).frame.radiance;
  EXPECT_EQ(std::memcmp(rerun.data(), first.data(), first.size() * sizeof(float)), 0);
}

// A pool of 1 node per pixel under 16 layers: the frame re-renders into a grown
// pool, matches the CPU composite and loses nothing; no node lands past the pool.
TEST_F(TransparencyRender, OverflowRerendersIntoAGrownPoolWithoutLosingFragments) {
  for (Transparency t : {Transparency::LinkedList, Transparency::Reference}) {
    renderer::FrameSettings s = plain_settings(t);
    s.transparency.knobs["initial-nodes-per-pixel"] = 1.0;
    renderer::Renderer r(ctx());
    const std::vector<Layer> layers = test_layers(16, 0.5f);
    const StackResult res = render_stack(r, layers, shuffled(16, 3), s);
    EXPECT_LE(res.error, 1e-3);
    EXPECT_EQ(res.frame.transparency.lost, 0u);
    EXPECT_EQ(res.frame.transparency.fragments, 16u * k_width * k_height);
    EXPECT_GE(res.frame.transparency.renders, 2u);
    const auto* list = dynamic_cast<const passes::ListTransparency*>(r.transparency());
    ASSERT_NE(list, nullptr);
    EXPECT_TRUE(list->guard_intact());
  }
}

// When the budget cannot hold the fragments, the shortfall is counted exactly
// and nothing is written past the pool.
TEST_F(TransparencyRender, ABudgetTooSmallReportsTheLostFragmentsAndStaysInBounds) {
  renderer::FrameSettings s = plain_settings(Transparency::LinkedList);
  s.transparency.knobs["initial-nodes-per-pixel"] = 1.0;
  const uint64_t capacity = uint64_t(k_width) * k_height * 2;
  s.transparency.knobs["pool-budget-bytes"] = double(capacity * 16);
  renderer::Renderer r(ctx());
  const StackResult res = render_stack(r, test_layers(8, 0.5f), shuffled(8, 5), s);
  EXPECT_EQ(res.frame.transparency.figure("pool-nodes"), double(capacity));
  EXPECT_EQ(res.frame.transparency.fragments, 8u * k_width * k_height);
  EXPECT_EQ(res.frame.transparency.lost, 8u * k_width * k_height - capacity);
  for (float v : res.frame.radiance) ASSERT_TRUE(std::isfinite(v));
  const auto* list = dynamic_cast<const passes::ListTransparency*>(r.transparency());
  ASSERT_NE(list, nullptr);
  EXPECT_TRUE(list->guard_intact());
}

// Past K x R fragments the farthest merge into one tail layer: counted, equal
// to the documented merge computed on the CPU, and independent of the draw order.
TEST_F(TransparencyRender, FragmentsBeyondTheSortLimitMergeCountedAndDeterministic) {
  renderer::FrameSettings s = plain_settings(Transparency::LinkedList);
  s.transparency.knobs["list-depth"] = 8;
  s.transparency.knobs["list-rounds"] = 1;
  renderer::Renderer r(ctx());
  const std::vector<Layer> layers = test_layers(16, 0.5f);
  const StackResult a = render_stack(r, layers, shuffled(16, 8), s);
  const StackResult b = render_stack(r, layers, shuffled(16, 9), s);
  EXPECT_EQ(a.frame.transparency.figure("merged"), double(8u * k_width * k_height));
  EXPECT_EQ(std::memcmp(a.frame.radiance.data(), b.frame.radiance.data(), a.frame.radiance.size() * sizeof(float)), 0);
  EXPECT_LE(max_relative_error(a.frame, composite_with_tail(layers, 8)), 1e-3);
  EXPECT_GT(a.error, 1e-4);  // the merge is an approximation: exact output would mean nothing merged
  // With enough walks the same stack is exact again.
  s.transparency.knobs["list-rounds"] = 2;
  EXPECT_LE(render_stack(r, layers, shuffled(16, 8), s).error, 1e-3);
}

TEST_F(TransparencyRender, AlphaZeroAndOneAreExactInEveryTechnique) {
  for (Transparency t : {Transparency::Forward, Transparency::Wboit,
                                  Transparency::LinkedList, Transparency::Reference}) {
    renderer::Renderer r(ctx());
    // alpha 0 in front of alpha 1: only the back layer shows, in every technique...
    std::vector<Layer> layers{{1.0, glm::vec3(5, 0, 0), 0.0f}, {2.0, glm::vec3(0.25f, 2.0f, 1e3f), 1.0f}};
    EXPECT_LE(render_stack(r, layers, {1, 0}, plain_settings(t)).error, 1e-3) << passes::technique_name(t);
    // ...and with a layer behind the alpha 1 one, in the sorted techniques (WBOIT averages it in).
    layers.push_back({3.0, glm::vec3(0, 0, 7), 0.5f});
    if (t != Transparency::Wboit) {
      EXPECT_LE(render_stack(r, layers, {2, 0, 1}, plain_settings(t)).error, 1e-3) << passes::technique_name(t);
    }
  }
}

TEST_F(TransparencyRender, ASceneWithoutBlendDrawsHasNoTransparencyPass) {
  renderer::Renderer r(ctx());
  const renderer::FrameSettings s = plain_settings(Transparency::LinkedList);
  std::vector<Layer> layers{{2.0, glm::vec3(1), 0.5f}};
  scene::Scene opaque = plane_stack(layers, {0});
  opaque.materials[0].alpha_mode = scene::AlphaMode::Opaque;
  r.load_scene(opaque);
  const std::string without = r.graph_dot(s);
  EXPECT_EQ(without.find("list."), std::string::npos);
  EXPECT_EQ(without.find("transparency"), std::string::npos);
  const renderer::Frame f = r.render(stack_view(k_width, k_height), s);
  EXPECT_FALSE(f.has_transparency);
  EXPECT_EQ(r.transparency(), nullptr);

  r.load_scene(plane_stack(layers, {0}));
  const std::string with = r.graph_dot(s);
  EXPECT_NE(with.find("list.insert"), std::string::npos);
  EXPECT_NE(with.find("list.resolve"), std::string::npos);
}

// KHR_materials_unlit with --atmosphere off: the EXR holds the base colour x
// COLOR_0 exactly, opaque or transparent, over a black background.
TEST_F(TransparencyRender, UnlitMaterialsShowTheirBaseColourTimesVertexColourExactly) {
  for (scene::AlphaMode mode : {scene::AlphaMode::Opaque, scene::AlphaMode::Blend}) {
    scene::Scene s = plane_stack({{2.0, glm::vec3(0.3f, 1.7f, 1234.5f), 1.0f}}, {0});
    s.materials[0].alpha_mode = mode;
    for (scene::Vertex& v : s.vertices) v.color = glm::vec4(0.5f, 2.0f, 0.1f, 1.0f);
    // Only the centre: a quad larger than the view still leaves no background.
    renderer::Renderer r(ctx());
    r.load_scene(s);
    renderer::FrameSettings settings = plain_settings(Transparency::Reference);
    const renderer::Frame f = r.render(stack_view(k_width, k_height), settings);
    const glm::vec3 expected = glm::vec3(0.3f, 1.7f, 1234.5f) * glm::vec3(0.5f, 2.0f, 0.1f);
    const size_t centre = (size_t(k_height / 2) * k_width + k_width / 2) * 4;
    for (int c = 0; c < 3; ++c) EXPECT_EQ(f.radiance[centre + c], expected[c]) << "channel " << c;
  }
  // And nothing drawn: black.
  scene::Scene empty = plane_stack({{2.0, glm::vec3(1), 1.0f}}, {0});
  for (scene::Vertex& v : empty.vertices) v.position.z = 5.0f;  // behind the camera
  renderer::Renderer r(ctx());
  r.load_scene(empty);
  const renderer::Frame f = r.render(stack_view(k_width, k_height), plain_settings(Transparency::Reference));
  for (size_t p = 0; p < size_t(k_width) * k_height; ++p)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(f.radiance[4 * p + c], 0.0f);
}

// A lit BLEND surface with alpha 1 gets the opaque pixel's radiance: same
// material functions, same lighting, same aerial perspective (per fragment).
TEST_F(TransparencyRender, ATransparentFragmentIsLitLikeAnOpaquePixel) {
  for (renderer::LightingMode lighting : {renderer::LightingMode::Plain, renderer::LightingMode::Atmosphere}) {
    scene::Scene s = plane_stack({{300.0, glm::vec3(1.0f), 1.0f}}, {0});
    s.materials[0].unlit = false;
    s.materials[0].metallic_factor = 0.0f;
    s.materials[0].roughness_factor = 0.6f;
    renderer::FrameSettings settings = plain_settings(Transparency::Reference);
    settings.lighting = lighting;
    settings.exposure_mode = skyglass::ExposureMode::Multiplier;
    settings.sun_direction = glm::normalize(glm::vec3(0.3f, 0.6f, 0.7f));
    renderer::Renderer r(ctx());  // one per lighting mode: the atmosphere's tables are computed once
    s.materials[0].alpha_mode = scene::AlphaMode::Opaque;
    r.load_scene(s);
    const renderer::Frame opaque = r.render(stack_view(k_width, k_height), settings);
    s.materials[0].alpha_mode = scene::AlphaMode::Blend;
    r.load_scene(s);
    for (Transparency technique : {Transparency::Reference, Transparency::Inferred}) {
      settings.transparency.technique = technique;
      const renderer::Frame blend = r.render(stack_view(k_width, k_height), settings);
      ASSERT_TRUE(blend.has_transparency);
      double worst = 0.0;
      for (size_t p = 0; p < size_t(k_width) * k_height; ++p)
        for (int c = 0; c < 3; ++c) {
          const double o = opaque.radiance[4 * p + c], b = blend.radiance[4 * p + c];
          worst = std::max(worst, std::abs(o - b) / std::max(std::abs(o), 1e-6));
        }
      // The G-buffer quantizes the normal to fp16; the transparent path keeps fp32.
      // Inferred lights a neighbouring G-buffer texel of its slot, up to 1 pixel
      // away (measured 2.4e-3; bound in docs/transparency.md).
      const double bound = technique == Transparency::Inferred ? 5e-3 : 2e-3;
      std::printf("%s, %s lighting: worst relative difference to the opaque pixel %.3g\n",
                  passes::technique_name(technique).data(),
                  lighting == renderer::LightingMode::Plain ? "plain" : "atmosphere", worst);
      EXPECT_LE(worst, bound) << passes::technique_name(technique) << " "
                              << (lighting == renderer::LightingMode::Plain ? "plain" : "atmosphere");
    }
  }
}

}  // namespace
}  // namespace skyglass::test
