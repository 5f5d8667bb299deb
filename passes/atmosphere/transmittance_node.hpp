#pragma once
// Transmittance node: T(r, mu) to the top of the atmosphere (RGBA32F, fp16 shows
// banding at the horizon). Reads the atmosphere uniforms; writes the persistent
// "atmosphere.transmittance" table that every later node and the renderer sample.
#include "engine/core/pipeline.hpp"
#include "passes/atmosphere/atmosphere_node.hpp"

namespace skyglass::passes::atmosphere {

class TransmittanceNode {
 public:
  explicit TransmittanceNode(core::Context& ctx);
  rg::ImageHandle add(rg::RenderGraph& graph, const NodeInputs& in, uint64_t cache_key) const;

 private:
  core::PipelineLayout layout_;
  core::Pipeline pipeline_;
};

}  // namespace skyglass::passes::atmosphere
