#pragma once
// Internal to the compiler: the working state the stages share and the stage
// entry points, in the order compile() runs them. Not part of the public API.
#include "rendergraph/compiled_graph.hpp"
#include "rendergraph/graph.hpp"

#include "rendergraph/source_location.hpp"
#include <string>
#include <string_view>
#include <vector>

namespace skyglass::rg::detail {

/// "file:line", with the repository root stripped from the file name.
std::string location(SourceLocation where);
/// "text (file:line)", with the repository root stripped from the file name.
std::string located(std::string_view text, SourceLocation where);
/// 'name' in single quotes, for messages.
std::string quoted(std::string_view name);

/// All accesses of one pass to one resource, merged into the state the pass needs.
struct Requirement {
  uint32_t resource = 0;
  ResourceKind kind = ResourceKind::Image;
  ResourceState state;        ///< union of stages and access; the one agreed layout
  bool write = false;         ///< any of the accesses writes
  VkImageUsageFlags image_usage = 0;
  VkBufferUsageFlags buffer_usage = 0;
};

enum class Fate : uint8_t { Executed, Culled, Skipped };

struct Work {
  const RenderGraph& graph;
  const CompileContext& context;
  std::vector<CompileError> errors;

  std::vector<std::vector<Requirement>> requirements;  ///< per pass, in first-access order
  std::vector<std::vector<uint32_t>> run_after;        ///< per pass: resolved run_after() targets
  std::vector<std::vector<uint32_t>> successors;       ///< per pass: every ordering edge
  std::vector<std::vector<uint32_t>> keep_predecessors;///< per pass: passes it needs (data, WAW, run_after)
  std::vector<uint32_t> topo;                          ///< all passes, deterministic topological order
  std::vector<Fate> fate;                              ///< per pass
  std::vector<uint32_t> order;                         ///< executed passes, in execution order
  CompiledGraph out;

  void error(CompileErrorKind kind, std::string_view pass, std::string_view resource,
             std::string_view access, std::string_view text, SourceLocation where);
};

// Stages, in the order compile() runs them (each in its own file).
void validate_accesses(Work& w);    // compile_validate.cpp: merge per-pass accesses, read-before-write, unknown passes
void check_cached_passes(Work& w);  // compile_cache.cpp: cached passes may write only persistent resources
void schedule(Work& w);             // compile_schedule.cpp: edges, topological order, cycles
void decide_cached(Work& w);        // compile_cache.cpp: which cached passes are skipped
void cull(Work& w);                 // compile_cull.cpp: keep what the outputs need
void order_executed(Work& w);       // compile_schedule.cpp: execution order of the surviving passes
void allocate(Work& w);             // compile_allocate.cpp: usage, lifetimes, alias groups
void derive_barriers(Work& w);      // compile_barriers.cpp: synchronization2 barriers, final states

}  // namespace skyglass::rg::detail
