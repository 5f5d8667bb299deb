// AlphaBlendModeTest (glTF sample model) in every transparency mode. Its README:
// the BLEND box's red "X" has zero alpha and must blend away, revealing a green
// check mark; MASK boxes cut the alpha ramp at their cutoffs; OPAQUE ignores alpha.
#include "model_render.hpp"

#include "engine/scene/scene.hpp"
#include "passes/transparency/technique_registry.hpp"
#include "tests/support/vulkan_test.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace skyglass::test {
namespace {

class AlphaBlendMode : public VulkanTest {};

ShotOptions options(skyglass::Transparency t) {
  ShotOptions o;
  o.width = 1200;  // the check marks under the boxes are small
  o.height = 360;
  o.margin = 1.02f;
  o.transparency.technique = t;
  return o;
}

double mean_ldr_difference(const ModelShot& a, const ModelShot& b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.frame.ldr.size(); ++i) sum += std::abs(int(a.frame.ldr[i]) - int(b.frame.ldr[i]));
  return sum / double(a.frame.ldr.size());
}

TEST_F(AlphaBlendMode, EveryTechniqueBlendsTheBlendBoxAndShowsNoRed) {
  const std::filesystem::path path = shared_model("AlphaBlendModeTest/glTF-Binary/AlphaBlendModeTest.glb");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no model " << path;
  const scene::Scene s = scene::load_gltf(path);
  ASSERT_TRUE(s.has_blend_materials());

  const ModelShot reference = shoot(ctx(), s, options(skyglass::Transparency::Reference));
  for (const passes::TechniqueEntry& technique : passes::techniques()) {  // every registered technique
    const skyglass::Transparency t = technique.technique;
    const ModelShot shot = shoot(ctx(), s, options(t));
    const ColourCounts c = count_colours(shot);
    EXPECT_EQ(c.red, 0u) << passes::technique_name(t);
    EXPECT_GT(c.green, c.geometry / 1000) << passes::technique_name(t);
    ASSERT_TRUE(shot.frame.has_transparency);
    const double difference = mean_ldr_difference(shot, reference);
    std::printf("%s: mean LDR difference to the reference %.4f\n", passes::technique_name(t).data(), difference);
    // One transparent layer per pixel: every technique is exact up to storage
    // precision (inferred too: its material pass applies the full-resolution
    // base colour, and its lighting varies little over the boxes).
    EXPECT_LT(difference, 0.05) << passes::technique_name(t);
    if (t == skyglass::Transparency::Inferred) {
      EXPECT_EQ(shot.frame.transparency.lost, 0u);  // one layer: every surface keeps its slot
      EXPECT_GT(shot.frame.transparency.fragments, 0u);
    }
  }

  // Drawing the BLEND materials as OPAQUE shows the red X: the check above can fail.
  scene::Scene opaque = s;
  for (scene::Material& m : opaque.materials)
    if (m.alpha_mode == scene::AlphaMode::Blend) m.alpha_mode = scene::AlphaMode::Opaque;
  EXPECT_GT(count_colours(shoot(ctx(), opaque, options(skyglass::Transparency::LinkedList))).red, 0u);
}

}  // namespace
}  // namespace skyglass::test
