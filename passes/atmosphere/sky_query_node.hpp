#pragma once
// Sky query node: evaluates the render-time atmosphere functions for a list of
// queries (shaders/atmosphere/atmosphere_query.comp), for `skyglass sky` and the
// tests. Reads the four tables and an imported query buffer; writes an imported
// result buffer (5 vec4 per query). A side effect: it always runs.
#include "engine/core/pipeline.hpp"
#include "passes/atmosphere/atmosphere_luts.hpp"

namespace skyglass::passes::atmosphere {

enum class QueryMode : uint32_t {
  SkyView = 0,  ///< (altitude m, view zenith deg, sun zenith deg, azimuth deg)
  Lookup = 1,   ///< (r km, mu, mu_s, nu) straight into the tables
};

class SkyQueryNode {
 public:
  static constexpr uint32_t k_vec4_per_result = 5;
  explicit SkyQueryNode(core::Context& ctx);
  void add(rg::RenderGraph& graph, const LutHandles& luts, VkSampler linear, rg::BufferHandle queries,
           rg::BufferHandle results, uint32_t count, QueryMode mode) const;

 private:
  core::PipelineLayout layout_;
  core::Pipeline pipeline_;
};

}  // namespace skyglass::passes::atmosphere
