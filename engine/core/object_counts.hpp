#pragma once
// Live Vulkan objects created through engine/core, counted per kind, process
// wide. A rig that renders for hours must hold a flat number of objects; the
// soak test reads these counts at the start and the end of its run. The
// per-context singletons (instance, device, queue's command pool, fence,
// pipeline cache) and one-submit command buffers are not counted.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace skyglass::core {

enum class ObjectKind : uint8_t {
  Buffer,
  Image,
  ImageView,
  Sampler,
  Pipeline,
  PipelineLayout,  ///< with its descriptor set layout
  QueryPool,
  DeviceMemory,
  Count_,
};

/// Live objects per ObjectKind, indexed by the enum.
struct ObjectCounts {
  std::array<int64_t, std::size_t(ObjectKind::Count_)> live{};
  int64_t operator[](ObjectKind k) const { return live[std::size_t(k)]; }
  int64_t total() const;
  /// "buffers 12, images 30, ..." for logs and test output.
  std::string describe() const;
  bool operator==(const ObjectCounts&) const = default;
};

void count_created(ObjectKind kind);
void count_destroyed(ObjectKind kind);
/// A snapshot of the live counts (thread-safe).
ObjectCounts live_objects();

}  // namespace skyglass::core
