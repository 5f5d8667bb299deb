// Texture filtering as a camera would see it, on the real models and a
// synthetic ground plane (docs/raster-fidelity.md):
// - Specks: a pixel that differs strongly from pixels 1-2 away on both sides
//   along a row or column while those two agree is a dot or a thin line no
//   camera would see. Before the vertex-stage UV fix, pixels along triangle
//   edges read a far too coarse mip level (lavapipe helper lanes): 31.1 per
//   mille on the truck view below and 4.7 on BoxTextured; a clean image keeps
//   a few on silhouettes and fine texture detail.
// - Anisotropic filtering keeps a stripe pattern visible on a ground plane at a
//   grazing angle, where isotropic filtering blurs it towards grey, and adds no
//   specks where the pattern is resolved.
#include "engine/core/driver_quirks.hpp"
#include "engine/io/png.hpp"
#include "engine/renderer/renderer.hpp"
#include "engine/scene/scene.hpp"
#include "model_render.hpp"
#include "passes/transparency/technique_registry.hpp"
#include "tests/support/vulkan_test.hpp"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

namespace skyglass {
namespace {

class TextureFidelityTest : public test::VulkanTest {};

/// The CLI's --eye/--look-at/--fov camera.
scene::ViewSetup look_at(glm::vec3 eye, glm::vec3 target, float fov_deg, float aspect) {
  scene::Camera cam;
  cam.world = glm::inverse(glm::lookAt(eye, target, glm::vec3(0, 1, 0)));
  cam.yfov = glm::radians(fov_deg);
  cam.znear = 0.05f;
  cam.zfar = 0.0f;
  return scene::camera_view(cam, aspect);
}

int channel_difference(const uint8_t* a, const uint8_t* b) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
  return d;
}

struct Specks {
  size_t pixels = 0, geometry = 0;
  double per_mille() const { return geometry ? 1000.0 * double(pixels) / double(geometry) : 0.0; }
};

/// Thin specks of the tonemapped image among the pixels with geometry: a pixel
/// more than 48 (of 255, any channel) from two pixels 1 or 2 away on either side
/// along a row or a column that agree within 8. That is a dot or line up to
/// 3 px wide on a flat surround; the wrong-level defect drew lines 2-3 px wide
/// (a 2x2 quad, widened to llvmpipe's 8-lane vector), which a 1 px test misses.
Specks specks(const renderer::Frame& f, uint32_t first_row = 0, uint32_t end_row = ~0u) {
  Specks r;
  const auto px = [&](uint32_t x, uint32_t y) { return &f.ldr[(size_t(y) * f.width + x) * 4]; };
  for (uint32_t y = std::max(first_row, 2u); y + 2 < std::min(end_row, f.height); ++y)
    for (uint32_t x = 2; x + 2 < f.width; ++x) {
      const uint8_t* c = px(x, y);
      // Geometry: an opaque surface, or (transparent surfaces have no distance)
      // anything brighter than the black background of plain lighting.
      if (!std::isfinite(f.distance[size_t(y) * f.width + x]) && c[0] == 0 && c[1] == 0 && c[2] == 0) continue;
      ++r.geometry;
      const auto speck_between = [&](const uint8_t* a, const uint8_t* b) {
        return channel_difference(a, b) <= 8 && channel_difference(c, a) > 48 && channel_difference(c, b) > 48;
      };
      bool speck = false;
      for (uint32_t l = 1; l <= 2 && !speck; ++l)
        for (uint32_t k = 1; k <= 2 && !speck; ++k)
          speck = speck_between(px(x - l, y), px(x + k, y)) || speck_between(px(x, y - l), px(x, y + k));
      if (speck) ++r.pixels;
    }
  return r;
}

renderer::Frame render_model(core::Context& ctx, const std::string& model, glm::vec3 eye, glm::vec3 target,
                             uint32_t width, uint32_t height) {
  const scene::Scene s = scene::load_gltf(test::shared_model(model));
  renderer::Renderer r(ctx);
  r.load_scene(s);
  renderer::FrameSettings settings;
  settings.width = width;
  settings.height = height;
  return r.render(look_at(eye, target, 45.0f, float(width) / float(height)), settings);
}

TEST_F(TextureFidelityTest, TexturedModelsShowNoDottedEdges) {
  struct View {
    const char* model;
    glm::vec3 eye, target;
    double bound_per_mille;
  };
  // Before the fix: BoxTextured 4.7, the truck 31.1 per mille (docs/raster-fidelity.md).
  const View views[] = {
      {"BoxTextured/glTF-Binary/BoxTextured.glb", {1.2f, 0.9f, 1.5f}, {0.0f, 0.0f, 0.0f}, 1.5},
      {"CesiumMilkTruck/glTF-Binary/CesiumMilkTruck.glb", {3.0f, 1.5f, 4.0f}, {0.0f, 1.2f, 0.0f}, 1.5},
  };
  for (const View& v : views) {
    const renderer::Frame f = render_model(ctx(), v.model, v.eye, v.target, 960, 540);
    const Specks iso = specks(f);
    std::printf("%s: %zu specks of %zu geometry pixels (%.3f per mille)\n", v.model, iso.pixels, iso.geometry,
                iso.per_mille());
    EXPECT_GT(iso.geometry, 50000u) << v.model;
    EXPECT_LT(iso.per_mille(), v.bound_per_mille) << v.model;
  }
}

/// A 64x64 black-and-white texture: texel (x, y) is white where `white(x, y)`.
scene::ImageData pattern(const char* name, bool (*white)(uint32_t, uint32_t)) {
  scene::ImageData img;
  img.name = name;
  img.width = img.height = 64;
  img.rgba8.resize(64 * 64 * 4);
  for (uint32_t y = 0; y < 64; ++y)
    for (uint32_t x = 0; x < 64; ++x)
      for (uint32_t c = 0; c < 4; ++c) img.rgba8[(y * 64 + x) * 4 + c] = c == 3 || white(x, y) ? 255 : 0;
  return img;
}

/// A square of two triangles at y = 0, 2 `half_m` wide, textured with `img`
/// repeated `repeats` times along each side.
scene::Scene textured_square(const scene::ImageData& img, float half_m, float repeats, bool blend) {
  scene::Scene s;
  s.source = "textured square (" + img.name + ")";
  s.images.push_back(img);
  scene::Material m;
  m.name = img.name;
  m.base_color_texture.image = 0;
  m.metallic_factor = 0.0f;
  m.roughness_factor = 1.0f;
  m.double_sided = true;
  if (blend) {
    m.alpha_mode = scene::AlphaMode::Blend;
    m.base_color_factor.a = 0.95f;
  }
  s.materials.push_back(m);
  const float h = half_m;
  const glm::vec3 c[4] = {{-h, 0, h}, {h, 0, h}, {h, 0, -h}, {-h, 0, -h}};
  const glm::vec2 uv[4] = {{0, 0}, {repeats, 0}, {repeats, repeats}, {0, repeats}};
  scene::Primitive p;
  p.index_count = 6;
  p.vertex_count = 4;
  for (int i = 0; i < 4; ++i) {
    scene::Vertex v;
    v.position = c[i];
    v.normal = glm::vec3(0, 1, 0);
    v.uv = uv[i];
    s.vertices.push_back(v);
    p.bounds.extend(c[i]);
  }
  for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) s.indices.push_back(i);
  s.primitives.push_back(p);
  s.draws.push_back({});
  s.bounds = p.bounds;
  return s;
}

/// A 2 km ground quad with a stripe texture (16 texels black, 16 white across u),
/// repeated every 2 m, seen from 1.6 m up along the stripes' normal direction:
/// far away the footprint is long in depth and narrow across, the case
/// anisotropic filtering exists for.
scene::Scene striped_ground() {
  // One texture repeat per 2 m: stripes 0.5 m wide.
  return textured_square(pattern("stripes", [](uint32_t x, uint32_t) { return (x / 16) % 2 == 1; }), 1000.0f, 1000.0f,
                         false);
}

/// Standard deviation of the tonemapped luminance over rows [y0, y1).
double row_contrast(const renderer::Frame& f, uint32_t y0, uint32_t y1) {
  double sum = 0.0, sum2 = 0.0;
  size_t n = 0;
  for (uint32_t y = y0; y < y1; ++y)
    for (uint32_t x = 0; x < f.width; ++x) {
      const uint8_t* p = &f.ldr[(size_t(y) * f.width + x) * 4];
      const double l = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      sum += l;
      sum2 += l * l;
      ++n;
    }
  const double mean = sum / double(n);
  return std::sqrt(std::max(0.0, sum2 / double(n) - mean * mean));
}

TEST_F(TextureFidelityTest, AnisotropicFilteringSharpensGrazingGroundWithoutSpeckle) {
  const scene::Scene s = striped_ground();
  renderer::FrameSettings settings;
  settings.width = 320;
  settings.height = 240;
  const scene::ViewSetup view = look_at({0.0f, 1.6f, 0.0f}, {0.0f, 1.0f, -20.0f}, 45.0f, 4.0f / 3.0f);
  renderer::Renderer r(ctx());
  r.load_scene(s, {.max_anisotropy = 1.0f});
  ASSERT_EQ(r.texture_anisotropy(), 1.0f);
  const renderer::Frame iso = r.render(view, settings);
  r.load_scene(s, {.max_anisotropy = 16.0f});
  if (r.texture_anisotropy() <= 1.0f) GTEST_SKIP() << "the device has no anisotropic filtering";
  const renderer::Frame aniso = r.render(view, settings);

  // The band of the ground 12-40 m away: rows between the horizon and the
  // foreground (the horizon is at y = 62 of 240 for this pitch).
  const glm::mat4 vp = view.projection * view.view;
  const auto row_of = [&](float z) {
    const glm::vec4 clip = vp * glm::vec4(0.0f, 0.0f, z, 1.0f);
    return uint32_t((clip.y / clip.w * 0.5f + 0.5f) * float(settings.height));
  };
  const uint32_t far_row = row_of(-40.0f), near_row = row_of(-12.0f);
  ASSERT_LT(far_row + 4, near_row);
  const double c_iso = row_contrast(iso, far_row, near_row), c_aniso = row_contrast(aniso, far_row, near_row);
  // Specks where the stripes are resolved (nearer than 12 m: 4 px and wider), and
  // over the whole frame (where far stripes 1-3 px wide count as specks too).
  const Specks near_iso = specks(iso, near_row), near_aniso = specks(aniso, near_row);
  const Specks all_iso = specks(iso), all_aniso = specks(aniso);
  std::printf(
      "stripes 12-40 m (rows %u-%u): luminance stddev isotropic %.2f, anisotropic x%.0f %.2f; "
      "specks nearer than 12 m %zu / %zu, whole frame %zu / %zu\n",
      far_row, near_row, c_iso, double(r.texture_anisotropy()), c_aniso, near_iso.pixels, near_aniso.pixels,
      all_iso.pixels, all_aniso.pixels);
  EXPECT_GT(c_aniso, 1.5 * c_iso) << "anisotropic filtering should keep the stripes visible";
  EXPECT_LE(near_aniso.pixels, near_iso.pixels + near_iso.pixels / 10 + 2)
      << "anisotropic filtering must not add specks where the pattern is resolved";
}

/// A quad of two triangles, textured with 8x8-texel black and white squares
/// (64x64 texels, one repeat), tilted away from the camera: level 0 shows flat
/// squares, every coarser level is grey, so a pixel that reads a wrong level is
/// a grey speck on a flat square. `blend`: drawn by the transparency technique.
scene::Scene checker_quad(bool blend) {
  return textured_square(pattern("checker", [](uint32_t x, uint32_t y) { return ((x / 8) + (y / 8)) % 2 == 1; }), 1.0f,
                         1.0f, blend);
}

// The G-buffer (nullopt) and every registered transparency technique.
std::vector<std::optional<skyglass::Transparency>> gbuffer_and_every_technique() {
  std::vector<std::optional<skyglass::Transparency>> paths{std::nullopt};
  for (const passes::TechniqueEntry& e : passes::techniques()) paths.emplace_back(e.technique);
  return paths;
}

class TechniqueTextureTest : public test::VulkanTest,
                             public ::testing::WithParamInterface<std::optional<skyglass::Transparency>> {};

// Every path that samples material textures (the G-buffer, and each
// transparency technique's own fragment shader) reads the level the footprint
// calls for along the quad's diagonal and edges.
TEST_P(TechniqueTextureTest, CheckerQuadShowsNoSpecks) {
  const auto technique = GetParam();
  renderer::Renderer r(ctx());
  r.load_scene(checker_quad(technique.has_value()));
  renderer::FrameSettings settings;
  settings.width = 320;
  settings.height = 240;
  settings.ambient = glm::vec3(0.6f);
  if (technique) settings.transparency.technique = *technique;
  const renderer::Frame f = r.render(look_at({0.0f, 1.2f, 2.2f}, {0.0f, 0.0f, -0.2f}, 45.0f, 4.0f / 3.0f), settings);
  ASSERT_EQ(f.has_transparency, technique.has_value());
  const Specks sp = specks(f);
  if (const char* out = std::getenv("SKYGLASS_TEST_PNG_DIR"))
    io::write_png(std::string(out) + "/checker-" +
                      (technique ? std::string(passes::technique_name(*technique)) : "gbuffer") + ".png",
                  f.width, f.height, f.ldr);
  std::printf("checker quad, %s: %zu specks of %zu geometry pixels\n",
              technique ? std::string(passes::technique_name(*technique)).c_str() : "g-buffer", sp.pixels, sp.geometry);
  EXPECT_GT(sp.geometry, 20000u);
  EXPECT_LT(sp.pixels, 40u);  // the quad's outline and corners
}

// Mesa llvmpipe 22.x's anisotropic filter scatters noise along texture edges
// under magnification, where a conforming one matches the isotropic result;
// default_anisotropy() leaves it off there for that reason. This asserts the
// defect where it is documented, so a fixed driver shows up.
TEST_F(TextureFidelityTest, AnisotropicFilteringOfMagnifiedEdges) {
  renderer::FrameSettings settings;
  settings.width = 320;
  settings.height = 240;
  settings.ambient = glm::vec3(0.6f);
  const scene::ViewSetup view = look_at({0.0f, 1.2f, 2.2f}, {0.0f, 0.0f, -0.2f}, 45.0f, 4.0f / 3.0f);
  renderer::Renderer r(ctx());
  r.load_scene(checker_quad(false), {.max_anisotropy = 1.0f});
  const Specks iso = specks(r.render(view, settings));
  r.load_scene(checker_quad(false), {.max_anisotropy = 16.0f});
  if (r.texture_anisotropy() <= 1.0f) GTEST_SKIP() << "the device has no anisotropic filtering";
  const Specks aniso = specks(r.render(view, settings));
  const core::DeviceInfo& d = ctx().info();
  std::printf("magnified checker (%s): specks isotropic %zu, anisotropic x%.0f %zu\n", d.driver_info.c_str(),
              iso.pixels, double(r.texture_anisotropy()), aniso.pixels);
  r.load_scene(checker_quad(false));
  if (core::driver_quirks(d).noisy_anisotropic_magnification) {
    EXPECT_GT(aniso.pixels, 5 * iso.pixels + 50);
    EXPECT_EQ(r.texture_anisotropy(), 1.0f) << "the default must leave the defective filter off";
  } else {
    EXPECT_GT(r.texture_anisotropy(), 1.0f) << "elsewhere the default is the device's maximum";
  }
}

INSTANTIATE_TEST_SUITE_P(Paths, TechniqueTextureTest, ::testing::ValuesIn(gbuffer_and_every_technique()),
                         [](const auto& param) {
                           if (!param.param) return std::string("GBuffer");
                           std::string n(passes::technique_name(*param.param));
                           n.erase(std::remove(n.begin(), n.end(), '-'), n.end());
                           return n;
                         });

}  // namespace
}  // namespace skyglass
