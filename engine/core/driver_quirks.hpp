#pragma once
// Known defects of Vulkan drivers that Skyglass works around, decided from the
// device's identity in one place. Each is proven by a test that asserts it
// where it is listed here, so a fixed driver shows up (docs/raster-fidelity.md).
#include "engine/core/context.hpp"

namespace skyglass::core {

struct DriverQuirks {
  /// Storage-buffer loads return 0 in fragment-shader helper lanes (Mesa
  /// llvmpipe 22.x), so derivatives of anything computed from them are wrong.
  /// Worked around for every driver: material texture coordinates come from
  /// the vertex stage (shaders/common/material_uv.glsl).
  bool zero_storage_loads_in_helper_lanes = false;
  /// Anisotropic filtering scatters noise along texture edges under
  /// magnification (Mesa llvmpipe 22.x): material textures default to
  /// isotropic filtering there (renderer::default_anisotropy).
  bool noisy_anisotropic_magnification = false;
};

DriverQuirks driver_quirks(const DeviceInfo& device);

}  // namespace skyglass::core
