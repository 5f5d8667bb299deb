#pragma once
// Turns a CompiledGraph into Vulkan commands: the compiler's barriers become
// vkCmdPipelineBarrier2 calls, and each surviving pass's execute() records its
// work. The executor never decides synchronization itself.
#include "rendergraph/compiled_graph.hpp"
#include "rendergraph/executor/resource_pool.hpp"
#include "rendergraph/graph.hpp"

#include <string>
#include <vector>

namespace skyglass::core {
class Context;
}

namespace skyglass::rg {

struct ExecuteOptions {
  /// Submit each pass on its own and wait for it, so its wall-clock time is
  /// exact (lavapipe's timestamps are unreliable for compute and clears).
  bool time_each_pass = false;
};

struct PassTiming {
  std::string name;
  double wall_ms = 0;  ///< submit → fence, only with time_each_pass
};

struct FrameStats {
  std::vector<PassTiming> passes;       ///< executed passes, in order
  std::vector<std::string> culled;      ///< names of culled passes
  std::vector<std::string> skipped;     ///< cached passes that did not run
  double frame_wall_ms = 0;             ///< record + submit + wait of the whole frame
  uint64_t transient_bytes = 0;
  uint64_t persistent_bytes = 0;
};

class Executor {
 public:
  explicit Executor(core::Context& ctx) : ctx_(ctx), pool_(ctx) {}

  ResourcePool& pool() { return pool_; }
  /// Compile context for the next frame (persistent states, cache keys).
  CompileContext compile_context(const RenderGraph& graph) const { return pool_.compile_context(graph); }

  /// Executes one frame and waits for it to finish.
  FrameStats execute(const RenderGraph& graph, const CompiledGraph& compiled, const ExecuteOptions& options = {});

 private:
  void record_barriers(VkCommandBuffer cmd, const std::vector<Barrier>& barriers) const;
  core::Context& ctx_;
  ResourcePool pool_;
};

}  // namespace skyglass::rg
