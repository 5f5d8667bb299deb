#include "rendergraph/executor/executor.hpp"

#include "engine/core/context.hpp"
#include "engine/core/timing.hpp"
#include "rendergraph/executor/pass_context.hpp"

#include <map>
#include <cstring>
#include <stdexcept>

namespace skyglass::rg {

const char* to_string(ConditionOutcome o) {
  switch (o) {
    case ConditionOutcome::Ran: return "ran";
    case ConditionOutcome::Discarded: return "discarded";
    case ConditionOutcome::Unknown: return "unknown";
  }
  return "(unknown outcome)";
}

ConditionalPassStats Executor::read_condition(const RenderGraph& graph, const CompiledGraph& compiled,
                                              uint32_t pass) const {
  const PassNode& p = graph.passes()[pass];
  ConditionalPassStats s{p.name, ConditionOutcome::Unknown, 0};
  const core::Buffer& predicate = pool_.buffer(p.condition);
  const bool host_visible = (compiled.resources[p.condition].final_state.access & VK_ACCESS_2_HOST_READ_BIT) != 0;
  const bool rewritten = graph.resources()[p.condition].version != p.condition_version;
  if (predicate.mapped() == nullptr || !host_visible || rewritten) return s;
  std::memcpy(&s.predicate, static_cast<const std::byte*>(predicate.mapped()) + p.condition_offset, sizeof s.predicate);
  s.outcome = s.predicate != 0 ? ConditionOutcome::Ran : ConditionOutcome::Discarded;
  return s;
}

void Executor::record_barriers(VkCommandBuffer cmd, const std::vector<Barrier>& barriers) const {
  if (barriers.empty()) return;
  std::vector<VkImageMemoryBarrier2> images;
  std::vector<VkBufferMemoryBarrier2> buffers;
  for (const Barrier& b : barriers) {
    if (b.kind == ResourceKind::Image) {
      const core::Image& image = pool_.image(b.resource);
      VkImageMemoryBarrier2 ib{};
      ib.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2;
      ib.srcStageMask = b.src.stages;
      ib.srcAccessMask = b.src.access;
      ib.dstStageMask = b.dst.stages;
      ib.dstAccessMask = b.dst.access;
      // An alias hand-off discards the previous owner's contents.
      ib.oldLayout = b.alias_handoff ? VK_IMAGE_LAYOUT_UNDEFINED : b.src.layout;
      ib.newLayout = b.dst.layout;
      ib.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
      ib.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
      ib.image = image.handle();
      ib.subresourceRange = {image.aspect(), 0, VK_REMAINING_MIP_LEVELS, 0, VK_REMAINING_ARRAY_LAYERS};
      images.push_back(ib);
    } else {
      const core::Buffer& buffer = pool_.buffer(b.resource);
      VkBufferMemoryBarrier2 bb{};
      bb.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2;
      bb.srcStageMask = b.src.stages;
      bb.srcAccessMask = b.src.access;
      bb.dstStageMask = b.dst.stages;
      bb.dstAccessMask = b.dst.access;
      bb.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
      bb.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
      bb.buffer = buffer.handle();
      bb.offset = 0;
      bb.size = VK_WHOLE_SIZE;
      buffers.push_back(bb);
    }
  }
  VkDependencyInfo dep{};
  dep.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO;
  dep.imageMemoryBarrierCount = static_cast<uint32_t>(images.size());
  dep.pImageMemoryBarriers = images.data();
  dep.bufferMemoryBarrierCount = static_cast<uint32_t>(buffers.size());
  dep.pBufferMemoryBarriers = buffers.data();
  vkCmdPipelineBarrier2(cmd, &dep);
}

FrameStats Executor::execute(const RenderGraph& graph, const CompiledGraph& compiled, const ExecuteOptions& options) {
  core::WallClock frame_clock;
  pool_.realize(graph, compiled);

  FrameStats stats;
  for (uint32_t p : compiled.culled) stats.culled.push_back(graph.passes()[p].name);
  for (uint32_t p : compiled.skipped_cached) stats.skipped.push_back(graph.passes()[p].name);

  VkCommandBuffer cmd = VK_NULL_HANDLE;
  for (size_t i = 0; i < compiled.order.size(); ++i) {
    const CompiledPass& cp = compiled.order[i];
    const PassNode& pass = graph.passes()[cp.pass];
    if (cmd == VK_NULL_HANDLE) cmd = ctx_.begin_commands();
    record_barriers(cmd, cp.barriers);
    PassContext pass_ctx(ctx_, cmd, graph, pass, pool_);
    // Barriers stay outside: only the pass's own draws and dispatches are predicated.
    if (pass.conditional())
      ctx_.cmd_begin_conditional_rendering(cmd, pool_.buffer(pass.condition).handle(), pass.condition_offset);
    const double record_start = core::cpu_time_ms(CLOCK_THREAD_CPUTIME_ID);
    pass.execute(pass_ctx);
    if (pass.conditional()) ctx_.cmd_end_conditional_rendering(cmd);
    PassTiming timing{pass.name};
    timing.record_cpu_ms = core::cpu_time_ms(CLOCK_THREAD_CPUTIME_ID) - record_start;
    const bool last = i + 1 == compiled.order.size();
    if (last) record_barriers(cmd, compiled.final_barriers);
    if (options.time_each_pass || last) {
      // One submission per pass gives its exact wall-clock time on any driver.
      const double cpu_start = core::cpu_time_ms();
      const double ms = ctx_.submit_and_wait(cmd);
      cmd = VK_NULL_HANDLE;
      if (options.time_each_pass) {
        timing.wall_ms = ms;
        timing.cpu_ms = core::cpu_time_ms() - cpu_start;
      }
    }
    stats.passes.push_back(timing);
  }
  if (compiled.order.empty() && !compiled.final_barriers.empty()) {
    cmd = ctx_.begin_commands();
    record_barriers(cmd, compiled.final_barriers);
    ctx_.submit_and_wait(cmd);
  }
  std::map<uint32_t, ConditionOutcome> outcomes;
  for (const CompiledPass& cp : compiled.order) {
    if (!graph.passes()[cp.pass].conditional()) continue;
    stats.conditional.push_back(read_condition(graph, compiled, cp.pass));
    outcomes[cp.pass] = stats.conditional.back().outcome;
  }
  pool_.commit_frame(graph, compiled, outcomes);
  stats.frame_wall_ms = frame_clock.elapsed_ms();
  stats.transient_bytes = pool_.transient_bytes();
  stats.persistent_bytes = pool_.persistent_bytes();
  return stats;
}

}  // namespace skyglass::rg
