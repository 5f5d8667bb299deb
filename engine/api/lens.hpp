#pragma once
// Lens models on the CPU: OpenCV's Brown-Conrady and Kannala-Brandt fisheye,
// their inversion, and the warp map that turns a wide pinhole render into the
// distorted image (renderer::FrameSettings::LensWarp).
#include "skyglass/types.hpp"

#include <glm/glm.hpp>

#include <memory>
#include <optional>
#include <vector>

namespace skyglass::api {

/// Rays further than this from the optical axis are not rendered (a pinhole
/// view cannot reach 90 degrees; near it the source image would explode).
constexpr double k_max_ray_angle_rad = 80.0 * 3.14159265358979323846 / 180.0;

/// Normalized pinhole (x, y) -> distorted normalized (x', y').
glm::dvec2 distort(const Distortion& d, glm::dvec2 p);
/// The inverse: distorted normalized -> pinhole normalized; nullopt where the
/// model does not invert (folds, rays past k_max_ray_angle_rad).
std::optional<glm::dvec2> undistort(const Distortion& d, glm::dvec2 distorted);

/// How to render and resample one distorted camera.
struct LensWarp {
  Intrinsics source;  ///< the wide pinhole view's intrinsics
  uint32_t source_width = 0, source_height = 0;
  std::shared_ptr<const std::vector<glm::vec2>> map;  ///< output pixel -> source pixel (negative: none)
};

/// Builds the warp for an output of width x height; throws Error InvalidRequest
/// when no output pixel sees anything.
LensWarp make_lens_warp(const Intrinsics& k, const Distortion& d, uint32_t width, uint32_t height);

}  // namespace skyglass::api
