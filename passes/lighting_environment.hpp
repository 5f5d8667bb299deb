#pragma once
// The lighting environment of a frame: every graph resource that lights a
// surface, published once per frame and read by each node that lights one
// (opaque lighting, every transparency technique, inferred lighting). A node
// learns the lighting mode from it alone and handles it in three calls, which
// hold the one table of each input's access, binding and descriptor:
//   * LightingLayout::bindings(): the environment's bindings of the node's
//     descriptor set layout (LIGHTING_ENV_BINDING_*, the same in every node;
//     shaders/common/lighting_environment.glsl declares them for GLSL);
//   * LightingEnvironment::read(): the graph reads, when the pass is set up;
//   * LightingEnvironment::write(): the descriptors, when the pass records.
//
// Why the environment's bindings share the node's set 0 instead of a set 1 of
// their own: every pass pushes its descriptors (core/descriptors.hpp), a
// pipeline layout may hold only one push-descriptor set, and a per-frame
// descriptor set written while the frame's command buffer records would need
// update-after-bind, which lavapipe lacks.
#include "engine/core/descriptors.hpp"
#include "passes/atmosphere/atmosphere_luts.hpp"
#include "passes/atmosphere/fast_sky_handles.hpp"
#include "rendergraph/graph.hpp"

#include <cstdint>
#include <vector>

namespace skyglass::rg {
class PassContext;
}

namespace skyglass::passes {

/// The parts of the environment a node reads (atmosphere parts are ignored in plain mode).
enum class LightingInput : uint8_t {
  Uniforms = 1,        ///< the lighting uniforms and, with the atmosphere, the LUTs' own uniforms
  Transmittance = 2,   ///< LUT: sun and surface attenuation
  Irradiance = 4,      ///< LUT: sky irradiance on surfaces
  Scattering = 8,      ///< LUTs: scattering and single Mie (sky and aerial perspective, full path)
  SkyView = 16,        ///< fast path: the sky-view table
  AerialFroxels = 32,  ///< fast path: the aerial-perspective froxels
  Shadow = 64,         ///< every mode: the sun's shadow map and its uniforms
};
constexpr LightingInput operator|(LightingInput a, LightingInput b) {
  return static_cast<LightingInput>(static_cast<uint8_t>(a) | static_cast<uint8_t>(b));
}
constexpr bool has_input(LightingInput set, LightingInput i) {
  return (static_cast<uint8_t>(set) & static_cast<uint8_t>(i)) != 0;
}
constexpr LightingInput operator&(LightingInput a, LightingInput b) {
  return static_cast<LightingInput>(static_cast<uint8_t>(a) & static_cast<uint8_t>(b));
}

/// The environment's part of a node's descriptor set layout for one lighting
/// configuration. A node makes one pipeline layout per configuration it draws
/// in (plain; atmosphere on the full path; atmosphere on the fast path).
struct LightingLayout {
  bool atmosphere = false;
  bool fast = false;  ///< the fast sky path (atmosphere only)
  LightingInput inputs = LightingInput::Uniforms;

  /// `inputs` as this configuration has them: plain lighting has only the
  /// uniforms, the full sky path no fast-path tables.
  LightingInput present() const;
  /// The bindings (LIGHTING_ENV_BINDING_*) of present() for `stages`.
  std::vector<core::DescriptorBinding> bindings(VkShaderStageFlags stages = VK_SHADER_STAGE_FRAGMENT_BIT) const;
};

/// The sun's shadow as the lighting reads it: ShadowUniforms and the cascade
/// atlas (D32), a comparison sampler that filters it and a plain one for PCSS's
/// blocker search. A frame without shadows has a 1x1 atlas and uniforms of 0
/// cascades, so the shaders need no variant and every lookup returns 1.
struct ShadowHandles {
  rg::BufferHandle uniforms;
  rg::ImageHandle map;
  VkSampler compare = VK_NULL_HANDLE;
  VkSampler depth = VK_NULL_HANDLE;
};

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
  ShadowHandles shadow;

  bool fast() const { return atmosphere && fast_sky.valid(); }
  /// Declares the reads of `inputs` in `stages` of the pass being set up and returns
  /// the environment with those handles (the parts not read are left as they were;
  /// fast-path parts are read only when the fast path runs).
  LightingEnvironment read(rg::PassBuilder& b, LightingInput inputs, rg::Stage stages) const;
  /// The layout of a node that reads `inputs` in this environment's configuration.
  LightingLayout layout(LightingInput inputs) const { return LightingLayout{atmosphere, fast(), inputs}; }
  /// Writes the descriptors of layout(inputs).present() into `writer`; call on
  /// the environment read() returned, while the pass records.
  void write(core::DescriptorWriter& writer, const rg::PassContext& pc, LightingInput inputs) const;
};

}  // namespace skyglass::passes
