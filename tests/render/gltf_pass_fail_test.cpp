// Pixel tests for the glTF sample models whose README defines a pass/fail
// look (green check marks vs red X's, arrows pointing at their targets, both
// sides of a plane lit). Each test also breaks the scene on purpose (a
// control) to show that the check can fail. Models come from the shared
// pool, or from the repo's assets/gltf copies; missing ones skip.
#include "model_render.hpp"
#include "tests/support/vulkan_test.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace skyglass {
namespace {

using test::ShotOptions;

class GltfPassFail : public test::VulkanTest {
 protected:
  // Prefers the repo's copy (always present in CI), else the shared pool.
  scene::Scene load(const std::string& relative) {
    const std::filesystem::path repo = std::filesystem::path(SKYGLASS_ASSET_DIR) / "gltf" / relative;
    const std::filesystem::path path = std::filesystem::exists(repo) ? repo : test::shared_model(relative);
    if (!std::filesystem::exists(path)) {
      skipped_ = true;
      return {};
    }
    return scene::load_gltf(path);
  }
  bool skipped_ = false;
};

#define LOAD_OR_SKIP(var, path)                      \
  scene::Scene var = load(path);                     \
  if (skipped_) GTEST_SKIP() << "no model " << path;

// README: "all of the boxes in the Test column should look very similar to
// the corresponding box in the Sample pass column ... green checkmarks,
// except the two clamp tests, which should be solid green boxes"; failures
// are red X's or red blocks.
TEST_F(GltfPassFail, TextureSettingsTestShowsOnlyGreen) {
  LOAD_OR_SKIP(s, "TextureSettingsTest/glTF-Binary/TextureSettingsTest.glb");
  const test::ColourCounts c = test::count_colours(test::shoot(ctx(), s));
  EXPECT_EQ(c.red, 0u);
  EXPECT_GT(c.green, c.geometry / 50) << "green " << c.green << " of " << c.geometry;

  // Control: REPEAT everywhere shows the clamp and mirror tests' red marks.
  scene::Scene broken = s;
  for (scene::SamplerDesc& d : broken.samplers) d.wrap_u = d.wrap_v = scene::Wrap::Repeat;
  EXPECT_GT(test::count_colours(test::shoot(ctx(), broken)).red, 50u);
}

// README: negatively scaled rows must cull their (now counter-clockwise)
// back faces, else red X's appear; mirrored spheres must be lit like the
// unmirrored ones.
TEST_F(GltfPassFail, NegativeScaleTestShowsNoRedAndMirroredSpheresMatch) {
  LOAD_OR_SKIP(s, "NegativeScaleTest/glTF-Binary/NegativeScaleTest.glb");
  const test::ModelShot shot = test::shoot(ctx(), s);
  const test::ColourCounts c = test::count_colours(shot);
  EXPECT_EQ(c.red, 0u);
  EXPECT_GT(c.green, c.geometry / 400);

  // The same primitive and material drawn mirrored and unmirrored: the
  // centre pixels of the two copies must be lit alike.
  int pairs = 0;
  for (size_t i = 0; i < s.draws.size(); ++i)
    for (size_t j = 0; j < s.draws.size(); ++j) {
      const scene::Draw &a = s.draws[i], &b = s.draws[j];
      if (a.primitive != b.primitive || a.flips_winding || !b.flips_winding) continue;
      const auto centre = [&](const scene::Draw& d) {
        return test::project(shot, s.primitives[d.primitive].bounds.transformed(d.world).center());
      };
      const glm::vec2 pa = centre(a), pb = centre(b);
      const double la = test::mean_luminance(shot, int(pa.x), int(pa.y), 1);
      const double lb = test::mean_luminance(shot, int(pb.x), int(pb.y), 1);
      EXPECT_NEAR(la, lb, 0.15 * std::max(la, lb) + 4.0) << "draws " << i << " and " << j;
      ++pairs;
    }
  EXPECT_GT(pairs, 0);

  // Control: ignoring the determinant culls the wrong faces.
  scene::Scene broken = s;
  for (scene::Draw& d : broken.draws) d.flips_winding = false;
  EXPECT_GT(test::count_colours(test::shoot(ctx(), broken)).red, 50u);
}

// Green blobs (4-connected) of the tonemapped image, as (centroid, pixel count).
std::vector<std::pair<glm::vec2, int>> green_blobs(const test::ModelShot& shot) {
  const int w = int(shot.width), h = int(shot.height);
  std::vector<int> label(size_t(w) * h, -1);
  std::vector<std::pair<glm::vec2, int>> blobs;
  for (int start = 0; start < w * h; ++start) {
    if (label[start] >= 0 || !test::is_green(&shot.frame.ldr[size_t(start) * 4])) continue;
    glm::vec2 sum(0);
    int n = 0;
    std::vector<int> stack{start};
    label[start] = int(blobs.size());
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      sum += glm::vec2(float(i % w), float(i / w));
      ++n;
      const int x = i % w, y = i / w;
      for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const int j = ny * w + nx;
        if (label[j] < 0 && test::is_green(&shot.frame.ldr[size_t(j) * 4])) {
          label[j] = int(blobs.size());
          stack.push_back(j);
        }
      }
    }
    blobs.emplace_back(sum / float(n), n);
  }
  return blobs;
}

// The test texture's diagonal stripes (yellow and cyan).
bool is_stripe(const uint8_t* p) {
  const bool yellow = p[0] > 170 && p[1] > 170 && p[2] < 130;
  const bool cyan = p[0] < 140 && p[1] > 170 && p[2] > 170;
  return yellow || cyan;
}

// README: OPAQUE ignores the texture's alpha (else a red X appears next to
// OPAQUE); MASK cuts the linear alpha ramp at alphaCutoff 0.25 / default 0.5 /
// 0.75, where a green triangle beside each box marks the expected cut. The
// BLEND box is drawn by the transparency pass, not here.
TEST_F(GltfPassFail, AlphaBlendModeTestOpaqueAndMaskShowNoRed) {
  LOAD_OR_SKIP(s, "AlphaBlendModeTest/glTF-Binary/AlphaBlendModeTest.glb");
  ShotOptions o;
  o.width = 1200;  // the check marks under the boxes are small
  o.height = 360;
  o.margin = 1.02f;
  const test::ModelShot shot = test::shoot(ctx(), s, o);
  const test::ColourCounts c = test::count_colours(shot);
  EXPECT_EQ(c.red, 0u);
  EXPECT_GT(c.green, c.geometry / 1000);

  // Each cutoff marker (a green triangle right of a box, above the label
  // row) sits at the top edge of the stripes that survive the mask.
  const auto cut_errors = [&](const test::ModelShot& sh) {
    std::vector<float> errors;
    for (const auto& [centre, pixels] : green_blobs(sh)) {
      if (pixels < 20 || centre.y > 0.8f * float(sh.height)) continue;  // label check marks
      // The first row in which most of the box's width is stripes (the
      // box's thin border may pick up a few stripe-coloured texels).
      int top = -1;
      for (int y = 0; y < int(sh.height) && top < 0; ++y) {
        int stripes = 0;
        for (int x = std::max(0, int(centre.x) - 90); x < int(centre.x) - 15; ++x)
          stripes += is_stripe(&sh.frame.ldr[(size_t(y) * sh.width + size_t(x)) * 4]);
        if (stripes > 40) top = y;
      }
      errors.push_back(std::abs(float(top) - centre.y));
    }
    return errors;
  };
  const std::vector<float> errors = cut_errors(shot);
  EXPECT_EQ(errors.size(), 3u);
  for (float e : errors) EXPECT_LT(e, 6.0f);

  // Control: OPAQUE materials that honour alpha (treated as MASK) show the red X.
  scene::Scene broken = s;
  for (scene::Material& m : broken.materials)
    if (m.alpha_mode == scene::AlphaMode::Opaque && m.base_color_texture.valid()) m.alpha_mode = scene::AlphaMode::Mask;
  EXPECT_GT(test::count_colours(test::shoot(ctx(), broken, o)).red, 20u);
  // Control: one cutoff (0.5) for every MASK material misplaces two of the cuts.
  broken = s;
  for (scene::Material& m : broken.materials) m.alpha_cutoff = 0.5f;
  int misplaced = 0;
  for (float e : cut_errors(test::shoot(ctx(), broken, o))) misplaced += e > 20.0f;
  EXPECT_EQ(misplaced, 2);
}

// A double-sided, normal-mapped plane: seen from either side with the sun
// behind the camera it is drawn and lit alike (back-face normals flipped).
TEST_F(GltfPassFail, TwoSidedPlaneIsLitFromBothSides) {
  LOAD_OR_SKIP(s, "TwoSidedPlane/glTF/TwoSidedPlane.gltf");
  double mean[2] = {0, 0};
  for (int side = 0; side < 2; ++side) {
    ShotOptions o;
    o.from = glm::vec3(0.0f, side == 0 ? 1.0f : -1.0f, 0.3f);
    o.up = glm::vec3(0, 0, -1);
    o.sun = o.from;
    const test::ModelShot shot = test::shoot(ctx(), s, o);
    const test::ColourCounts c = test::count_colours(shot);
    ASSERT_GT(c.geometry, uint64_t(o.width) * o.height / 5) << "side " << side;
    double sum = 0;
    for (size_t i = 0; i < size_t(o.width) * o.height; ++i)
      if (std::isfinite(shot.frame.distance[i])) sum += test::mean_luminance(shot, int(i % o.width), int(i / o.width), 0);
    mean[side] = sum / double(c.geometry);
  }
  EXPECT_GT(mean[0], 40.0);
  EXPECT_NEAR(mean[0], mean[1], 0.2 * mean[0]);
}

}  // namespace
}  // namespace skyglass
