#pragma once
// The compiler's output: plain data an executor turns into Vulkan commands, and
// that tests inspect without a GPU.
#include "rendergraph/persistent_id.hpp"
#include "rendergraph/types.hpp"

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include "rendergraph/source_location.hpp"
#include <string>
#include <vector>

namespace skyglass::rg {

class RenderGraph;

/// One synchronization2 barrier (image or buffer) recorded before a pass.
/// src.access holds only write bits (what needs making available); a write after
/// read has src.access NONE (an execution dependency). Buffers have both layouts
/// UNDEFINED. A barrier with src.layout == dst.layout is a pure memory/execution
/// dependency (e.g. storage write → storage read in GENERAL).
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
  /// False if only culled passes touch it. True when an executed pass touches it,
  /// or (persistent/imported only) a skipped cached pass does: keep its memory.
  bool used = false;
  uint32_t first_use = 0;            ///< position in CompiledGraph::order (0 if no executed pass uses it)
  uint32_t last_use = 0;
  /// Transients: union over the executed passes' accesses. Persistent/imported:
  /// union over every declared access (culled and skipped included), so creation
  /// flags stay the same from frame to frame.
  VkImageUsageFlags image_usage = 0;
  VkBufferUsageFlags buffer_usage = 0;
  int32_t alias_group = -1;          ///< transients only; -1 = own memory
  /// State after the last access (after the final barrier for imported resources).
  /// The executor stores it for persistent resources and passes it back as
  /// CompileContext::persistent[name].state next frame.
  ResourceState final_state;
};

/// Transients whose lifetimes do not overlap share one memory range.
/// Groups always have >= 2 members, all images or all buffers. Each member after
/// the first gets an alias_handoff barrier on its first use.
struct AliasGroup {
  std::vector<uint32_t> resources;   ///< in order of first use
  uint64_t size_estimate = 0;        ///< bytes: max over members (format size × texels)
};

// CompileErrorKind and to_string(CompileErrorKind) live in rendergraph/types.hpp.

struct CompileError {
  CompileErrorKind kind = CompileErrorKind::IncompatibleUsage;
  std::string pass;
  std::string resource;
  std::string access;
  SourceLocation where;
  std::string message;  ///< full sentence, names pass, resource, access and file:line
};

/// What the compiler needs to know about the world outside one frame's declaration.
struct CompileContext {
  struct PersistentInfo {
    ResourceState state;         ///< state the resource was left in last frame
    bool contents_valid = false; ///< false: never written, or its memory was recreated
  };
  std::map<PersistentId, PersistentInfo> persistent;  ///< by ResourceNode::persistent_id
  std::map<PersistentId, uint64_t> last_cache_keys;   ///< by PassNode::cache_id
};

struct CompiledGraph {
  /// Passes to execute, in order. Among passes ready at once the smallest name runs
  /// first, so the order does not depend on the declaration order.
  std::vector<CompiledPass> order;
  std::vector<uint32_t> culled;          ///< nothing consumes their output, no side effect (topological order)
  /// Cached passes whose key did not change and whose persistent outputs are valid:
  /// not executed, no barriers (topological order).
  std::vector<uint32_t> skipped_cached;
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
