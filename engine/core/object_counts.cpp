#include "engine/core/object_counts.hpp"

#include <atomic>

namespace skyglass::core {
namespace {

std::array<std::atomic<int64_t>, std::size_t(ObjectKind::Count_)> g_live{};

constexpr const char* k_names[] = {"buffers",          "images",      "image views",    "samplers",
                                   "pipelines",        "pipeline layouts", "query pools", "memory blocks"};
static_assert(std::size(k_names) == std::size_t(ObjectKind::Count_));

}  // namespace

void count_created(ObjectKind kind) { g_live[std::size_t(kind)].fetch_add(1, std::memory_order_relaxed); }

void count_destroyed(ObjectKind kind) { g_live[std::size_t(kind)].fetch_sub(1, std::memory_order_relaxed); }

ObjectCounts live_objects() {
  ObjectCounts c;
  for (std::size_t i = 0; i < c.live.size(); ++i) c.live[i] = g_live[i].load(std::memory_order_relaxed);
  return c;
}

int64_t ObjectCounts::total() const {
  int64_t t = 0;
  for (int64_t v : live) t += v;
  return t;
}

std::string ObjectCounts::describe() const {
  std::string s;
  for (std::size_t i = 0; i < live.size(); ++i) {
    if (i) s += ", ";
    s += std::string(k_names[i]) + " " + std::to_string(live[i]);
  }
  return s;
}

}  // namespace skyglass::core
