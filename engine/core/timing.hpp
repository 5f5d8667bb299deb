#pragma once
// GPU timestamps and a wall clock. On lavapipe a bare timestamp is queued into the
// next binned scene and reads ~0 ms around real work (lavapipe.md trap #1), so every
// timestamp here is followed by a full pipeline barrier.
#include <vulkan/vulkan_core.h>

#include <chrono>
#include <cstdint>
#include <ctime>
#include <vector>

namespace skyglass::core {

class Context;

class GpuTimer {
 public:
  /// Throws if the queue has no timestamps (timestampValidBits == 0) or max_timestamps == 0.
  GpuTimer(Context& ctx, uint32_t max_timestamps);
  ~GpuTimer();
  GpuTimer(GpuTimer&& other) noexcept;
  GpuTimer& operator=(GpuTimer&& other) noexcept;
  GpuTimer(const GpuTimer&) = delete;
  GpuTimer& operator=(const GpuTimer&) = delete;

  /// Resets all queries in `cmd` and starts counting indices from 0 again.
  void reset(VkCommandBuffer cmd);
  /// Timestamp at ALL_COMMANDS, then a full barrier; returns the query index.
  /// Throws std::out_of_range beyond max_timestamps.
  uint32_t write(VkCommandBuffer cmd);
  /// After the command buffer completed: ms of each timestamp relative to the first.
  std::vector<double> read_ms() const;
  uint32_t count() const { return count_; }

 private:
  Context* ctx_ = nullptr;
  VkQueryPool pool_ = VK_NULL_HANDLE;
  uint32_t capacity_ = 0;
  uint32_t count_ = 0;
};

class WallClock {
 public:
  WallClock() : start_(std::chrono::steady_clock::now()) {}
  double elapsed_ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
        .count();
  }
  void restart() { start_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point start_;
};

/// CPU time (ms) used so far by every thread of this process (CLOCK_PROCESS_CPUTIME_ID) or by
/// the calling thread (CLOCK_THREAD_CPUTIME_ID). On lavapipe the "GPU" is the process's own
/// rasteriser threads, so a pass's process CPU time is its cost even on a loaded machine,
/// where wall clock mostly measures the other jobs.
inline double cpu_time_ms(clockid_t clock = CLOCK_PROCESS_CPUTIME_ID) {
  timespec t{};
  clock_gettime(clock, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

}  // namespace skyglass::core
