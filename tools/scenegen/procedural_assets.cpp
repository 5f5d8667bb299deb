#include "tools/scenegen/procedural_assets.hpp"

#include "tools/scenegen/gltf_writer.hpp"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace skyglass::scenegen {
namespace {

// Integer hash noise in [0, 1): the same on every platform.
float hash01(uint32_t x, uint32_t y, uint32_t seed) {
  uint32_t h = x * 374761393u + y * 668265263u + seed * 2246822519u;
  h = (h ^ (h >> 13)) * 1274126177u;
  return static_cast<float>((h ^ (h >> 16)) & 0xFFFFFFu) / 16777216.0f;
}

TextureDesc texture(const char* file, uint32_t size) {
  TextureDesc t;
  t.file = file;
  t.width = t.height = size;
  t.rgba8.resize(size_t(size) * size * 4);
  return t;
}

void set(TextureDesc& t, uint32_t x, uint32_t y, glm::vec4 c) {
  uint8_t* p = &t.rgba8[(size_t(y) * t.width + x) * 4];
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(std::lround(std::clamp(c[i], 0.0f, 1.0f) * 255.0f));
}

// Leaves: clusters of round blobs, alpha 1 inside a blob and 0 elsewhere,
// inside an elliptic crown outline.
TextureDesc leaf_texture() {
  TextureDesc t = texture("leaves.png", 128);
  for (uint32_t y = 0; y < t.height; ++y)
    for (uint32_t x = 0; x < t.width; ++x) {
      const float u = (float(x) + 0.5f) / float(t.width) * 2 - 1, v = (float(y) + 0.5f) / float(t.height) * 2 - 1;
      const bool crown = u * u + v * v * 0.8f < 0.9f;
      const float n = hash01(x / 6, y / 6, 7) * 0.6f + hash01(x / 3, y / 3, 11) * 0.4f;
      const bool leaf = crown && n > 0.35f;
      const float shade = 0.6f + 0.4f * hash01(x, y, 3);
      set(t, x, y, leaf ? glm::vec4(0.18f * shade, 0.42f * shade, 0.12f * shade, 1) : glm::vec4(0.2f, 0.4f, 0.1f, 0));
    }
  return t;
}

// White pickets with pointed tops and two rails; gaps are alpha 0.
TextureDesc picket_texture() {
  TextureDesc t = texture("picket.png", 128);
  for (uint32_t y = 0; y < t.height; ++y)
    for (uint32_t x = 0; x < t.width; ++x) {
      const uint32_t col = x % 32;  // 4 pickets per texture
      const float top = 16.0f + std::abs(float(col) - 10.0f) * 1.5f;
      const bool picket = col < 20 && float(y) > top;
      const bool rail = (y > 40 && y < 50) || (y > 100 && y < 110);
      const float grain = 0.85f + 0.15f * hash01(x, y / 4, 5);
      set(t, x, y, picket || rail ? glm::vec4(0.9f * grain, 0.88f * grain, 0.84f * grain, 1) : glm::vec4(0.9f, 0.9f, 0.9f, 0));
    }
  return t;
}

// Diagonal wire mesh: thin lines on a diamond grid.
TextureDesc chainlink_texture() {
  TextureDesc t = texture("chainlink.png", 64);
  for (uint32_t y = 0; y < t.height; ++y)
    for (uint32_t x = 0; x < t.width; ++x) {
      const uint32_t a = (x + y) % 16, b = (x + 64 - y) % 16;
      const bool wire = a < 2 || b < 2;
      set(t, x, y, wire ? glm::vec4(0.55f, 0.57f, 0.6f, 1) : glm::vec4(0.5f, 0.5f, 0.5f, 0));
    }
  return t;
}

// Leaves for blended foliage: the same crown, but each blob's alpha falls off
// smoothly from 0.9 at its centre to 0 at its rim, so most covered texels are
// partially transparent (the paper's "leaves" case: what a technique does with
// many overlapping soft layers). Colour stays the leaf colour under alpha 0 so
// filtering does not darken the rims.
TextureDesc soft_leaf_texture() {
  TextureDesc t = texture("leaves_soft.png", 128);
  for (uint32_t y = 0; y < t.height; ++y)
    for (uint32_t x = 0; x < t.width; ++x) {
      const float u = (float(x) + 0.5f) / float(t.width) * 2 - 1, v = (float(y) + 0.5f) / float(t.height) * 2 - 1;
      const float crown = std::clamp((0.9f - (u * u + v * v * 0.8f)) * 4.0f, 0.0f, 1.0f);
      const float n = hash01(x / 6, y / 6, 7) * 0.6f + hash01(x / 3, y / 3, 11) * 0.4f;
      const float alpha = 0.9f * crown * std::clamp((n - 0.3f) / 0.35f, 0.0f, 1.0f);
      const float shade = 0.6f + 0.4f * hash01(x, y, 3);
      set(t, x, y, glm::vec4(0.2f * shade, 0.45f * shade, 0.12f * shade, alpha));
    }
  return t;
}

// A tree: a trunk and seven leaf cards (six vertical around the axis, one
// horizontal), 3.6 m wide, with `leaves` on the cards.
void write_tree(const std::filesystem::path& dir, const char* name, MaterialDesc leaves, TextureDesc leaf) {
  GltfWriter w;
  MeshData trunk;
  trunk.box({-0.15f, 0.0f, -0.15f}, {0.15f, 2.2f, 0.15f});
  w.add_primitive(trunk, w.add_material({"bark", {0.35f, 0.24f, 0.15f, 1}, 0, 0.9f}));
  // Six vertical cards around the trunk axis and one horizontal, 3.6 m wide.
  MeshData cards;
  const float r = 1.8f, y0 = 1.4f, y1 = 5.2f;
  for (int i = 0; i < 6; ++i) {
    const float a = float(i) * glm::pi<float>() / 6.0f;
    const glm::vec3 d(std::cos(a) * r, 0, std::sin(a) * r);
    cards.quad(glm::vec3(-d.x, y0, -d.z), glm::vec3(d.x, y0, d.z), glm::vec3(d.x, y1, d.z), glm::vec3(-d.x, y1, -d.z));
  }
  cards.quad({-r, 3.4f, r}, {r, 3.4f, r}, {r, 3.4f, -r}, {-r, 3.4f, -r});
  leaves.texture = w.add_texture(std::move(leaf));
  w.add_primitive(cards, w.add_material(leaves));
  w.write(dir, name);
}

// A 4 m fence segment along +X, 1.2 m (picket) or 2 m (chain-link) high.
void write_fence(const std::filesystem::path& dir, const char* name, TextureDesc tex, float height, float repeat) {
  GltfWriter w;
  MeshData m;
  m.quad({0, 0, 0}, {4, 0, 0}, {4, height, 0}, {0, height, 0}, repeat, 1);
  m.box({-0.05f, 0, -0.05f}, {0.05f, height + 0.05f, 0.05f});
  MaterialDesc mat{name, {1, 1, 1, 1}, 0, 0.8f, "MASK", 0.5f, true};
  mat.texture = w.add_texture(std::move(tex));
  w.add_primitive(m, w.add_material(mat));
  w.write(dir, name);
}

// A pane of glass in the XY plane facing +Z, centred on the origin.
void write_pane(const std::filesystem::path& dir, const char* name, float width, float height, glm::vec4 tint) {
  GltfWriter w;
  MeshData m;
  m.quad({-width / 2, -height / 2, 0}, {width / 2, -height / 2, 0}, {width / 2, height / 2, 0},
         {-width / 2, height / 2, 0});
  w.add_primitive(m, w.add_material({name, tint, 0, 0.05f, "BLEND", 0.5f, true}));
  w.write(dir, name);
}

}  // namespace

void write_procedural_assets(const std::filesystem::path& dir) {
  write_tree(dir, "tree", {"leaves", {1, 1, 1, 1}, 0, 0.7f, "MASK", 0.5f, true}, leaf_texture());
  write_tree(dir, "tree_blend", {"leaves_soft", {1, 1, 1, 1}, 0, 0.7f, "BLEND", 0.5f, true}, soft_leaf_texture());
  write_fence(dir, "fence_picket", picket_texture(), 1.2f, 2.0f);
  write_fence(dir, "fence_chainlink", chainlink_texture(), 2.0f, 8.0f);
  write_pane(dir, "window", 1.0f, 1.0f, {0.55f, 0.7f, 0.8f, 0.35f});
  write_pane(dir, "windshield", 1.0f, 1.0f, {0.5f, 0.6f, 0.65f, 0.25f});
  write_pane(dir, "side_window", 1.0f, 1.0f, {0.45f, 0.5f, 0.55f, 0.4f});
}

}  // namespace skyglass::scenegen
