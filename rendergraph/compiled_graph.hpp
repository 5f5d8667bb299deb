#pragma once
// The compiler's output: plain data an executor turns into Vulkan commands, and
// that tests inspect without a GPU.
#include "rendergraph/types.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <source_location>
#include <string>
#include <vector>

namespace skyglass::rg {

class RenderGraph;

/// One synchronization2 barrier (image or buffer) recorded before a pass.
struct Barrier {
  ResourceKind kind = ResourceKind::Image;
  uint32_t resource = 0;
  ResourceState src;  ///< src.layout = old layout
  ResourceState dst;  ///< dst.layout = new layout
  /// True when this barrier hands aliased memory over from another transient
  /// (`alias_previous`), so the contents are discarded (old layout UNDEFINED).
  bool alias_handoff = false;
  uint32_t alias_previous = 0;
  friend bool operator==(const Barrier&, const Barrier&) = default;
};

struct CompiledPass {
  uint32_t pass = 0;                 ///< index into RenderGraph::passes()
  std::vector<Barrier> barriers;     ///< recorded before the pass executes
};

struct CompiledResource {
  uint32_t resource = 0;             ///< index into RenderGraph::resources()
  bool used = false;                 ///< false if only culled passes touch it
  uint32_t first_use = 0;            ///< position in CompiledGraph::order
  uint32_t last_use = 0;
  VkImageUsageFlags image_usage = 0;   ///< union over all surviving accesses
  VkBufferUsageFlags buffer_usage = 0;
  int32_t alias_group = -1;          ///< transients only; -1 = own memory
  ResourceState final_state;         ///< state after the last access (for persistent tracking)
};

/// Transients whose lifetimes do not overlap share one memory range.
struct AliasGroup {
  std::vector<uint32_t> resources;   ///< in order of first use
  uint64_t size_estimate = 0;        ///< bytes: max over members (format size × texels)
};

enum class CompileErrorKind : uint8_t {
  Cycle,
  ReadBeforeWrite,     ///< a transient read before any pass wrote it
  StaleHandle,         ///< an older version used after a newer one was written
  IncompatibleUsage,   ///< e.g. a buffer access on an image, sampled depth as color target, two writers of one version
  InvalidHandle,
  UnknownPass,         ///< run_after names no pass
  DuplicateName,
};
const char* to_string(CompileErrorKind k);

struct CompileError {
  CompileErrorKind kind;
  std::string pass;
  std::string resource;
  std::string access;
  std::source_location where;
  std::string message;  ///< full sentence, names pass, resource, access and file:line
};

/// What the compiler needs to know about the world outside one frame's declaration.
struct CompileContext {
  struct PersistentInfo {
    ResourceState state;         ///< state the resource was left in last frame
    bool contents_valid = false; ///< false: never written, or its memory was recreated
  };
  std::map<std::string, PersistentInfo, std::less<>> persistent;  ///< by resource name
  std::map<std::string, uint64_t, std::less<>> last_cache_keys;   ///< by pass name
};

struct CompiledGraph {
  std::vector<CompiledPass> order;       ///< passes to execute, in order
  std::vector<uint32_t> culled;          ///< nothing consumes their output, no side effect
  std::vector<uint32_t> skipped_cached;  ///< cached passes whose key did not change
  std::vector<CompiledResource> resources;  ///< one per RenderGraph resource, same index
  std::vector<AliasGroup> alias_groups;
  std::vector<Barrier> final_barriers;   ///< after the last pass (imported final states)

  /// Graphviz dump: passes as boxes (culled dashed, skipped-cached dotted),
  /// resources as ellipses labelled with lifetime and [first, last] use.
  std::string to_dot(const RenderGraph& graph) const;
};

struct CompileResult {
  std::optional<CompiledGraph> graph;  ///< set when errors is empty
  std::vector<CompileError> errors;    ///< every problem at once
  bool ok() const { return graph.has_value(); }
  /// All messages, one per line.
  std::string error_text() const;
};

/// Orders, culls, derives barriers and lifetimes, and groups aliases. Pure C++.
CompileResult compile(const RenderGraph& graph, const CompileContext& context = {});

}  // namespace skyglass::rg
