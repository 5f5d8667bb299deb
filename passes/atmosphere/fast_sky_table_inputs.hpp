#pragma once
// What the fast sky path's two table nodes (SkyViewNode, AerialPerspectiveNode)
// share: both are compute passes that read the same per-frame blocks and the
// same precomputed LUTs, and bind them in the same order at the start of their
// descriptor sets; they differ only in their outputs (and the froxels' camera).
// The per-frame blocks are bound as read-only storage buffers
// (passes/atmosphere/frame_blocks.hpp says why): lavapipe 22.3 would otherwise
// recompile the node's shader at every dispatch whose uniform values changed,
// which for these nodes is every frame the camera or the sun moves.
#include "engine/core/descriptors.hpp"
#include "passes/atmosphere/atmosphere_luts.hpp"
#include "rendergraph/graph.hpp"

#include <string>
#include <vector>

namespace skyglass::rg {
class PassContext;
}

namespace skyglass::passes::atmosphere {

/// The inputs a table node declared in setup(), for its execute().
struct FastSkyTableInputs {
  LutHandles luts;            ///< uniforms, transmittance, scattering, single Mie; irradiance if `with_irradiance`
  rg::BufferHandle lighting;  ///< AtmosphericLightingUniforms
  VkSampler linear = VK_NULL_HANDLE;
  bool with_irradiance = false;
};

/// The shared part of a table node's set is FAST_SKY_TABLE_BINDING_* (shaders/shared/bindings.h):
/// AtmosphereUniforms and AtmosphericLightingUniforms (storage buffers, frame_blocks.glsl), the
/// transmittance, scattering and single Mie tables[, irradiance] (sampled linearly).
struct OwnBinding {
  uint32_t binding = 0;
  VkDescriptorType type = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
};

/// A compute layout: the shared bindings, then `own` (the node's outputs and extra inputs), no push constants.
core::PipelineLayout fast_sky_table_layout(core::Context& ctx, const std::string& name, bool with_irradiance,
                                           const std::vector<OwnBinding>& own);

/// Declares the shared reads (compute stage) in a table node's setup().
FastSkyTableInputs read_fast_sky_table_inputs(rg::PassBuilder& b, const LutHandles& luts, rg::BufferHandle lighting,
                                              VkSampler linear, bool with_irradiance);

/// Writes the shared bindings in execute().
void write_fast_sky_table_inputs(core::DescriptorWriter& writer, const rg::PassContext& pc,
                                 const FastSkyTableInputs& in);

}  // namespace skyglass::passes::atmosphere
