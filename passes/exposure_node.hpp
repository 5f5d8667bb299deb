#pragma once
// Exposure pass: turns a manual EV100, a raw multiplier, or the frame's average
// log luminance (auto exposure) into the multiplier the tonemap applies.
// Reads: linear HDR radiance (auto only). Writes: a 16-byte storage buffer.
#include "engine/core/pipeline.hpp"
#include "engine/core/sampler.hpp"
#include "engine/include/skyglass/enums.hpp"
#include "rendergraph/graph.hpp"

#include <glm/glm.hpp>

namespace skyglass::passes {

struct ExposureSettings {
  ExposureMode mode = ExposureMode::Multiplier;
  float value = 1.0f;             ///< multiplier or EV100
  float compensation_ev = 0.0f;   ///< auto only
  glm::vec3 channel_scale{1.0f};  ///< lighting units -> photometric linear RGB
};

class ExposureNode {
 public:
  explicit ExposureNode(core::Context& ctx);
  rg::BufferHandle add(rg::RenderGraph& graph, rg::ImageHandle hdr, const ExposureSettings& settings) const;

 private:
  core::PipelineLayout layout_;
  core::Pipeline pipeline_;
  core::Sampler nearest_;
};

}  // namespace skyglass::passes
