#pragma once
// The frame's HDR images from the lighting on: the radiance and the distance to
// the camera. The opaque lighting makes them; transparency, the lens warp,
// exposure, tonemap and readback read them, and a pass that changes them
// returns the new versions in the same struct. Their formats are frame-wide.
#include "rendergraph/graph.hpp"

#include <vulkan/vulkan_core.h>

namespace skyglass::passes {

/// Linear HDR radiance, RGBA; fp32 so an unlit colour comes out exactly.
inline constexpr VkFormat k_radiance_format = VK_FORMAT_R32G32B32A32_SFLOAT;
/// Metres from the camera; +inf for background pixels.
inline constexpr VkFormat k_distance_format = VK_FORMAT_R32_SFLOAT;

struct FrameImages {
  rg::ImageHandle radiance;
  rg::ImageHandle distance;
};

}  // namespace skyglass::passes
