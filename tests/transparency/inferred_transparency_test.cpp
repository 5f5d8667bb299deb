// Inferred lighting (passes/transparency/inferred_transparency.hpp) on lavapipe,
// validation + synchronization validation on: the plane-stack matrix of the
// other techniques against the fp64 CPU composite, with the documented limits
// (docs/transparency.md): up to 3 layers exact, a 4th layer or two overlapping
// layers of one stipple slot dropped and counted, lit layers at reduced
// lighting resolution within the stated bounds of the reference technique.
#include "plane_stack.hpp"

#include "passes/transparency/inferred_transparency.hpp"
#include "passes/transparency/technique_registry.hpp"
#include "tests/support/vulkan_test.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace skyglass::test {
namespace {

using skyglass::Transparency;

// Relative error to the fp64 composite of the layers that are kept (docs/transparency.md):
// fp32 lighting buffer and normalized DSF weights.
constexpr double k_kept_layers_bound = 1e-4;

renderer::FrameSettings inferred_settings(uint32_t scale) {
  renderer::FrameSettings s = plain_settings(Transparency::Inferred);
  s.transparency.knobs["inferred-lighting-scale"] = scale;
  return s;
}

class InferredLighting : public VulkanTest {};

// The other techniques' matrix: N in {1, 2, 4, 8, 16, 64} x alpha in {0.05, 0.5,
// 0.95}, saturated and HDR colours, shuffled draw order, at lighting scales 1, 2, 4.
// Up to 3 layers the image is the exact composite; from the 4th on, the slots
// (back-to-front rank mod 3, the nearest of a slot keeps its texels) hold the 3
// nearest layers, so the image is their exact composite and the N - 3 farther
// layers are lost, every one of their fragments counted.
TEST_F(InferredLighting, PlaneStacksKeepTheThreeNearestLayersAndCountTheRest) {
  const uint64_t pixels = uint64_t(k_width) * k_height;
  for (uint32_t scale : {1u, 2u, 4u}) {
    renderer::Renderer r(ctx());
    double worst_kept = 0.0, worst_full = 0.0;
    for (uint32_t n : {1u, 2u, 4u, 8u, 16u, 64u})
      for (float alpha : {0.05f, 0.5f, 0.95f}) {
        const std::vector<Layer> layers = test_layers(n, alpha);
        const StackResult res = render_stack(r, layers, shuffled(n, n * 7 + 1), inferred_settings(scale));
        const uint64_t lost = n > 3 ? uint64_t(n - 3) * pixels : 0;
        EXPECT_EQ(res.frame.transparency.fragments, uint64_t(n) * pixels) << "scale " << scale << " N " << n;
        EXPECT_EQ(res.frame.transparency.lost, lost) << "scale " << scale << " N " << n;
        const double kept = max_relative_error(res.frame, composite_over_black(nearest_layers(layers, 3)));
        EXPECT_LE(kept, k_kept_layers_bound) << "scale " << scale << " N " << n << " alpha " << alpha;
        if (n <= 3) {
          EXPECT_LE(res.error, k_kept_layers_bound) << "scale " << scale << " N " << n;
        }
        worst_kept = std::max(worst_kept, kept);
        worst_full = std::max(worst_full, res.error);
      }
    std::printf("inferred scale %u: worst error vs the 3 nearest layers %.3g, vs all layers %.3g\n", scale, worst_kept,
                worst_full);
    // The dropped layers show: against the full composite the error is large.
    EXPECT_GT(worst_full, 0.1) << "scale " << scale;
  }
}

// Two overlapping layers that take the same slot: four layers whose ranks give
// the farthest and the nearest slot 0, the middle two moved behind the camera
// (their sort distances, hence the slots, unchanged). Only the nearest of the
// two visible layers shows; every fragment of the other is counted lost.
TEST_F(InferredLighting, TwoLayersOfOneSlotKeepTheNearerAndCountTheOther) {
  const std::vector<Layer> layers = test_layers(4, 0.5f);
  scene::Scene s = plane_stack(layers, {0, 1, 2, 3});
  for (uint32_t draw : {1u, 2u})
    for (uint32_t v = 0; v < 4; ++v) s.vertices[draw * 4 + v].position.z *= -1.0f;
  renderer::Renderer r(ctx());
  r.load_scene(s);
  const renderer::FrameSettings settings = inferred_settings(1);
  const renderer::Frame f = r.render(stack_view(k_width, k_height), settings);
  ASSERT_TRUE(f.has_transparency);
  const uint64_t pixels = uint64_t(k_width) * k_height;
  EXPECT_EQ(f.transparency.fragments, 2 * pixels);
  EXPECT_EQ(f.transparency.lost, pixels);
  EXPECT_LE(max_relative_error(f, composite_over_black({layers[0]})), k_kept_layers_bound);
  EXPECT_GT(max_relative_error(f, composite_over_black({layers[0], layers[3]})), 0.1);
  for (float v : f.radiance) ASSERT_TRUE(std::isfinite(v));

  // The same two layers with the other two out of the scene get slots 0 and 1: both show.
  r.load_scene(plane_stack({layers[0], layers[3]}, {0, 1}));
  const renderer::Frame both = r.render(stack_view(k_width, k_height), settings);
  EXPECT_EQ(both.transparency.lost, 0u);
  EXPECT_LE(max_relative_error(both, composite_over_black({layers[0], layers[3]})), k_kept_layers_bound);
}

// Slots follow the depth order, not the draw order: bit-identical over permutations.
TEST_F(InferredLighting, OutputDoesNotDependOnTheDrawOrder) {
  const std::vector<Layer> layers = test_layers(8, 0.5f);
  renderer::Renderer r(ctx());
  const std::vector<float> first = render_stack(r, layers, shuffled(8, 1), inferred_settings(2)).frame.radiance;
  for (uint32_t seed = 2; seed <= 4; ++seed) {
    const std::vector<float> other = render_stack(r, layers, shuffled(8, seed), inferred_settings(2)).frame.radiance;
    ASSERT_EQ(other.size(), first.size());
    EXPECT_EQ(std::memcmp(other.data(), first.data(), first.size() * sizeof(float)), 0) << "permutation " << seed;
  }
}

// Lit layers (plain sun + ambient, metallic 0, roughness 0.5): the lighting is
// computed per G-buffer texel of each layer's slot and filtered, so it differs
// from the per-fragment lighting of the reference technique by how much the
// view-dependent specular changes across 2 x scale pixels (here 1.9 degrees per
// pixel: 48 x 32 at a 60 degree field of view). Bounds: docs/transparency.md.
TEST_F(InferredLighting, LitLayersStayWithinTheDocumentedBoundOfTheReference) {
  const std::vector<Layer> layers = test_layers(3, 0.5f);
  renderer::Renderer r(ctx());
  r.load_scene(scene::layer_stack(layers, {2, 0, 1}, true));
  renderer::FrameSettings s = plain_settings(Transparency::Reference);
  s.sun_direction = glm::normalize(glm::vec3(0.3f, 0.6f, 0.7f));
  const renderer::Frame reference = r.render(stack_view(k_width, k_height), s);
  for (uint32_t scale : {1u, 2u, 4u}) {
    s.transparency.technique = Transparency::Inferred;
    s.transparency.knobs["inferred-lighting-scale"] = scale;
    const renderer::Frame f = r.render(stack_view(k_width, k_height), s);
    double sq = 0.0, ref_sq = 0.0, worst = 0.0;
    for (size_t i = 0; i < f.radiance.size(); ++i) {
      if (i % 4 == 3) continue;
      const double d = double(f.radiance[i]) - reference.radiance[i];
      sq += d * d;
      ref_sq += double(reference.radiance[i]) * reference.radiance[i];
      worst = std::max(worst, std::abs(d));
    }
    const double rms = std::sqrt(ref_sq / double(f.radiance.size() / 4 * 3));
    const double rmse = std::sqrt(sq / double(f.radiance.size() / 4 * 3)) / rms;
    std::printf("inferred lit, scale %u: RMSE / RMS %.3g, max error / RMS %.3g\n", scale, rmse, worst / rms);
    EXPECT_EQ(f.transparency.lost, 0u);
    // Measured 3.5e-3 / 9.7e-3 / 2.4e-2 (RMSE) and 0.039 / 0.096 / 0.18 (max) at
    // scales 1 / 2 / 4; the bounds leave 1.4-1.6x for driver and compiler noise.
    const double rmse_bound = scale == 1 ? 5e-3 : scale == 2 ? 1.5e-2 : 3.5e-2;
    const double max_bound = scale == 1 ? 6e-2 : scale == 2 ? 0.15 : 0.25;
    EXPECT_LE(rmse, rmse_bound) << "scale " << scale;
    EXPECT_LE(worst / rms, max_bound) << "scale " << scale;
    if (scale > 1) {
      EXPECT_GT(rmse, 1e-3) << "a coarser lighting must cost accuracy, or the scale did not apply";
    }
  }
}

TEST_F(InferredLighting, ALightingScaleOtherThan124IsRejected) {
  EXPECT_THROW(passes::InferredTransparency(ctx(), 3u), std::invalid_argument);
  passes::TransparencySettings s;
  s.technique = Transparency::Inferred;
  s.knobs["inferred-lighting-scale"] = 3;
  EXPECT_THROW(passes::make_transparency(ctx(), s), std::invalid_argument);
}

}  // namespace
}  // namespace skyglass::test
