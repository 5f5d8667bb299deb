#include "engine/core/timing.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "engine/core/context.hpp"
#include "engine/core/errors.hpp"
#include "engine/core/object_counts.hpp"

namespace skyglass::core {

GpuTimer::GpuTimer(Context& ctx, uint32_t max_timestamps) : ctx_(&ctx), capacity_(max_timestamps) {
  if (max_timestamps == 0) throw std::invalid_argument("GpuTimer: max_timestamps must be > 0");
  if (ctx.timestamp_valid_bits() == 0)
    throw std::runtime_error("GpuTimer: the queue of '" + ctx.info().name +
                             "' has no timestamps; time whole submits with WallClock instead");
  VkQueryPoolCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO;
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = max_timestamps;
  vk_check(vkCreateQueryPool(ctx.device(), &info, nullptr, &pool_), "vkCreateQueryPool");
  count_created(ObjectKind::QueryPool);
  // Queries start undefined; a host reset (hostQueryReset) makes a forgotten reset() harmless.
  vkResetQueryPool(ctx.device(), pool_, 0, max_timestamps);
}

GpuTimer::~GpuTimer() {
  if (pool_) {
    vkDestroyQueryPool(ctx_->device(), pool_, nullptr);
    count_destroyed(ObjectKind::QueryPool);
  }
}

GpuTimer::GpuTimer(GpuTimer&& other) noexcept
    : ctx_(other.ctx_),
      pool_(std::exchange(other.pool_, VK_NULL_HANDLE)),
      capacity_(other.capacity_),
      count_(other.count_) {}

GpuTimer& GpuTimer::operator=(GpuTimer&& other) noexcept {
  if (this != &other) {
    if (pool_) {
    vkDestroyQueryPool(ctx_->device(), pool_, nullptr);
    count_destroyed(ObjectKind::QueryPool);
  }
    ctx_ = other.ctx_;
    pool_ = std::exchange(other.pool_, VK_NULL_HANDLE);
    capacity_ = other.capacity_;
    count_ = other.count_;
  }
  return *this;
}

void GpuTimer::reset(VkCommandBuffer cmd) {
  vkCmdResetQueryPool(cmd, pool_, 0, capacity_);
  count_ = 0;
}

uint32_t GpuTimer::write(VkCommandBuffer cmd) {
  if (count_ >= capacity_)
    throw std::out_of_range("GpuTimer: more than " + std::to_string(capacity_) +
                            " timestamps; create the timer with a larger max_timestamps");
  const uint32_t index = count_++;
  vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_, index);
  // Full barrier: the timestamp cannot drift into the next batch of work (trap #1).
  VkMemoryBarrier2 barrier{};
  barrier.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2;
  barrier.srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  barrier.srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT;
  barrier.dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  barrier.dstAccessMask = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT;
  VkDependencyInfo dependency{};
  dependency.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO;
  dependency.memoryBarrierCount = 1;
  dependency.pMemoryBarriers = &barrier;
  vkCmdPipelineBarrier2(cmd, &dependency);
  return index;
}

std::vector<double> GpuTimer::read_ms() const {
  std::vector<double> ms;
  if (count_ == 0) return ms;
  std::vector<uint64_t> ticks(count_);
  vk_check(vkGetQueryPoolResults(ctx_->device(), pool_, 0, count_, ticks.size() * sizeof(uint64_t),
                                 ticks.data(), sizeof(uint64_t),
                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
           "vkGetQueryPoolResults (timestamps)");
  const uint32_t bits = ctx_->timestamp_valid_bits();
  const uint64_t mask = bits >= 64 ? ~0ull : (1ull << bits) - 1;
  const double period_ns = static_cast<double>(ctx_->limits().timestampPeriod);
  ms.reserve(count_);
  for (uint64_t t : ticks) {
    const uint64_t delta = ((t & mask) - (ticks[0] & mask)) & mask;  // wraps like the counter
    ms.push_back(static_cast<double>(delta) * period_ns * 1e-6);
  }
  return ms;
}

}  // namespace skyglass::core
