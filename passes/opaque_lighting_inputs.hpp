#pragma once
// What both opaque lighting nodes (plain and atmospheric) read besides the
// lighting environment: the camera and the G-buffer, at OPAQUE_LIGHTING_BINDING_*
// (shaders/shared/bindings.h), sampled with nearest filtering.
#include "engine/core/descriptors.hpp"
#include "passes/gbuffer_node.hpp"
#include "passes/lighting_environment.hpp"
#include "rendergraph/graph.hpp"

#include <vector>

namespace skyglass::rg {
class PassContext;
}

namespace skyglass::passes {

struct OpaqueLightingInputs {
  rg::BufferHandle camera;  ///< CameraUniforms
  GbufferOutputs gbuffer;
};

/// The camera and G-buffer bindings, then `environment`'s, all fragment stage.
std::vector<core::DescriptorBinding> opaque_lighting_bindings(const LightingLayout& environment);

/// Declares the reads (fragment stage) in the lighting pass's setup.
OpaqueLightingInputs read_opaque_lighting_inputs(rg::PassBuilder& b, rg::BufferHandle camera,
                                                 const GbufferOutputs& gbuffer);

/// Writes the camera and G-buffer descriptors in execute; `nearest` samples the G-buffer.
void write_opaque_lighting_inputs(core::DescriptorWriter& writer, const rg::PassContext& pc,
                                  const OpaqueLightingInputs& in, VkSampler nearest);

}  // namespace skyglass::passes
