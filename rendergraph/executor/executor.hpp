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
  /// CPU time of the whole process from submit to fence (lavapipe: the rasteriser
  /// threads doing the pass's work), only with time_each_pass.
  double cpu_ms = 0;
  /// CPU time of the recording thread in the pass's execute callback (command recording).
  double record_cpu_ms = 0;
};

/// What the GPU did with an executed conditional pass (PassBuilder::conditional_on).
enum class ConditionOutcome : uint8_t {
  Ran,        ///< the predicate was non-zero: its draws and dispatches ran
  Discarded,  ///< the predicate was 0: they were discarded
  Unknown,    ///< the host cannot read the predicate (see Executor::execute)
};
const char* to_string(ConditionOutcome o);

struct ConditionalPassStats {
  std::string name;
  ConditionOutcome outcome = ConditionOutcome::Unknown;
  uint32_t predicate = 0;  ///< the value read (Ran / Discarded only)
};

struct FrameStats {
  std::vector<PassTiming> passes;       ///< executed passes, in order
  std::vector<std::string> culled;      ///< names of culled passes
  std::vector<std::string> skipped;     ///< cached passes that did not run
  /// Executed conditional passes, in order, with what their predicate decided.
  std::vector<ConditionalPassStats> conditional;
  double frame_wall_ms = 0;             ///< record + submit + wait of the whole frame
  uint64_t transient_bytes = 0;
  uint64_t persistent_bytes = 0;
};

class Executor {
 public:
  explicit Executor(core::Context& ctx) : ctx_(ctx), pool_(ctx) {}

  ResourcePool& pool() { return pool_; }
  const ResourcePool& pool() const { return pool_; }
  /// Compile context for the next frame (persistent states, cache keys).
  CompileContext compile_context(const RenderGraph& graph) const { return pool_.compile_context(graph); }

  /// Executes one frame and waits for it to finish.
  ///
  /// A conditional pass is recorded between vkCmdBegin/EndConditionalRenderingEXT
  /// on its predicate (the device must have features().conditional_rendering).
  /// After the frame the executor reads the predicate to learn whether the pass
  /// ran, which it can when the buffer is host-mapped, the graph leaves it
  /// host-visible (an imported buffer whose final state includes HOST_READ), and
  /// no later pass wrote it; otherwise the outcome is Unknown. It matters for a
  /// cached conditional pass: Ran commits its new key; Discarded keeps the old key
  /// (its outputs still hold what that key made); Unknown forgets the key, so the
  /// pass runs again the next time it is in a frame.
  FrameStats execute(const RenderGraph& graph, const CompiledGraph& compiled, const ExecuteOptions& options = {});

 private:
  void record_barriers(VkCommandBuffer cmd, const std::vector<Barrier>& barriers) const;
  ConditionalPassStats read_condition(const RenderGraph& graph, const CompiledGraph& compiled, uint32_t pass) const;
  core::Context& ctx_;
  ResourcePool pool_;
};

}  // namespace skyglass::rg
