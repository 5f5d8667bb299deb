#pragma once
// The lighting environment of a frame: every graph resource that lights a
// surface, published once per frame and read by each node that lights one
// (opaque lighting, every transparency technique, inferred lighting). A node
// learns the lighting mode from it alone, and declares its reads through
// read(), which holds the one table of how each input is accessed.
#include "passes/atmosphere/atmosphere_luts.hpp"
#include "passes/atmosphere/fast_sky_handles.hpp"
#include "rendergraph/graph.hpp"

#include <cstdint>

namespace skyglass::passes {

/// The parts of the environment a node reads (atmosphere parts are ignored in plain mode).
enum class LightingInput : uint8_t {
  Uniforms = 1,        ///< the lighting uniforms and, with the atmosphere, the LUTs' own uniforms
  Transmittance = 2,   ///< LUT: sun and surface attenuation
  Irradiance = 4,      ///< LUT: sky irradiance on surfaces
  Scattering = 8,      ///< LUTs: scattering and single Mie (sky and aerial perspective, full path)
  SkyView = 16,        ///< fast path: the sky-view table
  AerialFroxels = 32,  ///< fast path: the aerial-perspective froxels
};
constexpr LightingInput operator|(LightingInput a, LightingInput b) {
  return static_cast<LightingInput>(static_cast<uint8_t>(a) | static_cast<uint8_t>(b));
}
constexpr bool has_input(LightingInput set, LightingInput i) {
  return (static_cast<uint8_t>(set) & static_cast<uint8_t>(i)) != 0;
}

struct LightingEnvironment {
  /// PlainLightingUniforms, or AtmosphericLightingUniforms when `atmosphere`.
  rg::BufferHandle uniforms;
  bool atmosphere = false;
  /// Atmosphere only: the precomputed tables and the sampler that reads them
  /// (linear, clamp to edge).
  atmosphere::LutHandles luts;
  VkSampler lut_sampler = VK_NULL_HANDLE;
  /// Atmosphere on the fast sky path: the per-frame tables (invalid: full path).
  atmosphere::FastSkyHandles fast_sky;

  bool fast() const { return atmosphere && fast_sky.valid(); }
  /// Declares the reads of `inputs` in `stages` of the pass being set up and returns
  /// the environment with those handles (the parts not read are left as they were;
  /// fast-path parts are read only when the fast path runs).
  LightingEnvironment read(rg::PassBuilder& b, LightingInput inputs, rg::Stage stages) const;
};

}  // namespace skyglass::passes
