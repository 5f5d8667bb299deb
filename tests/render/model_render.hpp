// Helpers for the model pixel tests: load a model from the shared pool (or
// skip), render it from an axis-aligned camera on lavapipe, and classify the
// pixels of the tonemapped image.
#pragma once

#include "engine/core/context.hpp"
#include "engine/renderer/renderer.hpp"
#include "engine/scene/scene.hpp"
#include "engine/scene/view.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>

namespace skyglass::test {

/// A sample model: the repo's copy under assets/gltf when there is one, else
/// the shared model pool (SKYGLASS_SHARED_ASSET_DIR) next to the checkout.
std::filesystem::path shared_model(const std::string& relative);

struct ModelShot {
  scene::ViewSetup view;
  renderer::Frame frame;
  uint32_t width = 0, height = 0;
};

struct ShotOptions {
  uint32_t width = 320, height = 240;
  /// The camera sits on this side of the scene bounds and looks back at their centre.
  glm::vec3 from{0.0f, 0.0f, 1.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  bool orthographic = true;
  float margin = 1.1f;  ///< fraction of the bounds' extent that fills the frame
  /// Towards the sun; by default from over the camera's shoulder.
  std::optional<glm::vec3> sun;
  /// How BLEND materials are drawn.
  passes::TransparencySettings transparency;
  bool gbuffer_material_variants = true;  ///< FrameSettings::gbuffer_material_variants
};

/// Renders `s` looking at its bounds from `o.from`.
ModelShot shoot(core::Context& ctx, const scene::Scene& s, const ShotOptions& o = {});

/// Pixel classes of the tonemapped (8-bit sRGB) image, as a glTF test
/// model's README means them.
bool is_red(const uint8_t* rgba);    ///< a red "X" / red block
bool is_green(const uint8_t* rgba);  ///< a green check mark / green block

struct ColourCounts {
  uint64_t red = 0, green = 0, geometry = 0;  ///< geometry: pixels with finite distance
};
ColourCounts count_colours(const ModelShot& shot);

/// Mean luminance of the tonemapped pixels inside a square of `radius` around (x, y).
double mean_luminance(const ModelShot& shot, int x, int y, int radius);

/// Pixel position of a world point in the shot.
glm::vec2 project(const ModelShot& shot, glm::vec3 world);

}  // namespace skyglass::test
