#pragma once
// What every atmosphere precomputation node shares: the inputs each one is
// given (the uniform buffer, a linear sampler, the knobs), table descriptions,
// and the dispatch helper. The nodes are cached passes, so everything they write
// is a persistent graph image.
#include "engine/atmosphere/lut_settings.hpp"
#include "engine/core/descriptors.hpp"
#include "passes/atmosphere/precomputation_names.hpp"
#include "rendergraph/graph.hpp"
#include "shaders/shared/atmosphere_types.hpp"

#include <string>
#include <vector>

namespace skyglass::core {
class Pipeline;
}
namespace skyglass::rg {
class PassContext;
}

namespace skyglass::passes::atmosphere {

namespace atmo = skyglass::atmosphere;

struct NodeInputs {
  rg::BufferHandle uniforms;  ///< AtmosphereUniforms, read by every node at binding 0
  VkSampler linear = VK_NULL_HANDLE;
  const atmo::LutSettings* settings = nullptr;
  /// The names of the node's persistent tables and passes: one precomputation
  /// per band of wavelengths keeps its own tables (spectrum.hpp).
  PrecomputationNames names;
};

inline constexpr VkFormat k_fp32 = VK_FORMAT_R32G32B32A32_SFLOAT;
inline constexpr VkFormat k_fp16 = VK_FORMAT_R16G16B16A16_SFLOAT;

inline VkFormat scattering_format(const atmo::LutSettings& s) { return s.fp32_scattering ? k_fp32 : k_fp16; }

/// A 4D table packed as (nu * mu_s) x mu x r.
inline rg::ImageDesc table4d(const atmo::ScatteringSize& z, VkFormat format) {
  return rg::ImageDesc{z.nu * z.mu_s, z.mu, z.r, 1, 1, format};
}
inline rg::ImageDesc table2d(uint32_t w, uint32_t h) { return rg::ImageDesc{w, h, 1, 1, 1, k_fp32}; }

inline glm::uvec4 size4(const atmo::ScatteringSize& z) { return {z.r, z.mu, z.mu_s, z.nu}; }

inline uint32_t groups(uint32_t n, uint32_t local) { return (n + local - 1) / local; }

/// One binding of a node's set: its number (a name from shaders/shared/bindings.h) and type.
struct NodeBinding {
  uint32_t binding = 0;
  VkDescriptorType type = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
};

/// A compute layout: ATMOSPHERE_NODE_BINDING_UNIFORMS (the uniform buffer), then
/// `rest`, all compute stage, with room for AtmospherePrecomputeConstants.
core::PipelineLayout make_layout(core::Context& ctx, const std::string& name, const std::vector<NodeBinding>& rest,
                                 uint32_t push_bytes = sizeof(gpu::AtmospherePrecomputeConstants));

/// What every precomputation pass declares first in its setup: the uniforms
/// (compute stage) and its cache key under cache id `id` (its PrecomputationNames
/// pass id). Returns the uniforms' handle for execute.
rg::BufferHandle declare_node_pass(rg::PassBuilder& b, const NodeInputs& in, const rg::PersistentId& id,
                                   uint64_t cache_key);

/// One precomputation dispatch, recorded in a pass's execute: the uniforms at
/// ATMOSPHERE_NODE_BINDING_UNIFORMS, then the node's tables and buffers, then
/// the pipeline, the descriptors and the push constants, and the dispatch.
///
///   NodeDispatch(pc, pipeline_, d.uniforms)
///       .sampled(ATMOSPHERE_X_BINDING_TRANSMITTANCE, d.transmittance, d.sampler)
///       .storage(ATMOSPHERE_X_BINDING_OUT, d.out)
///       .dispatch(constants, groups(w, 8), groups(h, 8), 1);
class NodeDispatch {
 public:
  NodeDispatch(rg::PassContext& pc, const core::Pipeline& pipeline, rg::BufferHandle uniforms);
  /// A table read through `sampler` (linear, clamp to edge).
  NodeDispatch& sampled(uint32_t binding, rg::ImageHandle table, VkSampler sampler);
  /// A table written or accumulated as a storage image.
  NodeDispatch& storage(uint32_t binding, rg::ImageHandle table);
  NodeDispatch& buffer(uint32_t binding, rg::BufferHandle buffer);
  /// Binds the pipeline, pushes the descriptors and `constants` (the layout's
  /// push-constant range), and dispatches x * y * z workgroups.
  template <typename Constants>
  void dispatch(const Constants& constants, uint32_t x, uint32_t y, uint32_t z) {
    record(&constants, sizeof constants, x, y, z);
  }

 private:
  void record(const void* constants, uint32_t bytes, uint32_t x, uint32_t y, uint32_t z);
  rg::PassContext& pc_;
  const core::Pipeline& pipeline_;
  core::DescriptorWriter writer_;
};

}  // namespace skyglass::passes::atmosphere
