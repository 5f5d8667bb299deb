// Lifetimes, usage flags and memory aliasing. Why: a frame's transients (G-buffer,
// HDR target, ...) are each needed only between their first and last use, so
// transients whose [first, last] ranges do not overlap can share one memory range.
// Greedy first fit in order of first use (ties by name): each transient joins the
// first group of its kind whose last member ended strictly before it starts.
// Images alias only images and buffers only buffers. Groups of one are dropped
// (alias_group = -1: the resource gets its own memory).
//
// Usage flags: a transient's come from the passes that execute; a persistent or
// imported resource's come from every declared access, culled or skipped included,
// so its creation flags do not change from frame to frame (which would recreate it).
#include "rendergraph/access_info.hpp"
#include "rendergraph/compile_internal.hpp"

#include <algorithm>

namespace skyglass::rg::detail {

void allocate(Work& w) {
  const auto& passes = w.graph.passes();
  const auto& resources = w.graph.resources();
  w.out.resources.assign(resources.size(), {});
  std::vector<bool> executed_use(resources.size(), false);
  for (uint32_t r = 0; r < resources.size(); ++r) w.out.resources[r].resource = r;

  for (uint32_t p = 0; p < passes.size(); ++p) {
    for (const Requirement& req : w.requirements[p]) {
      CompiledResource& cr = w.out.resources[req.resource];
      const bool transient = resources[req.resource].lifetime == Lifetime::Transient;
      // Used: touched by a pass that executes, or a persistent/imported resource
      // touched by a skipped pass (its memory and contents must be kept).
      if (w.fate[p] == Fate::Executed || (!transient && w.fate[p] == Fate::Skipped)) cr.used = true;
      if (!transient || w.fate[p] == Fate::Executed) {
        cr.image_usage |= req.image_usage;
        cr.buffer_usage |= req.buffer_usage;
      }
    }
  }
  for (uint32_t pos = 0; pos < w.order.size(); ++pos) {
    for (const Requirement& req : w.requirements[w.order[pos]]) {
      CompiledResource& cr = w.out.resources[req.resource];
      if (!executed_use[req.resource]) cr.first_use = pos;
      cr.last_use = pos;
      executed_use[req.resource] = true;
    }
  }

  std::vector<uint32_t> candidates;
  for (uint32_t r = 0; r < resources.size(); ++r)
    if (resources[r].lifetime == Lifetime::Transient && executed_use[r]) candidates.push_back(r);
  std::sort(candidates.begin(), candidates.end(), [&](uint32_t a, uint32_t b) {
    const CompiledResource &ra = w.out.resources[a], &rb = w.out.resources[b];
    if (ra.first_use != rb.first_use) return ra.first_use < rb.first_use;
    return resources[a].name < resources[b].name;
  });
  std::vector<AliasGroup> groups;
  std::vector<ResourceKind> group_kind;
  std::vector<uint32_t> group_end;  // last_use of the group's latest member
  for (uint32_t r : candidates) {
    const CompiledResource& cr = w.out.resources[r];
    size_t g = 0;
    while (g < groups.size() && (group_kind[g] != resources[r].kind || group_end[g] >= cr.first_use))
      ++g;
    if (g == groups.size()) {
      groups.emplace_back();
      group_kind.push_back(resources[r].kind);
      group_end.push_back(0);
    }
    const uint64_t bytes = resources[r].kind == ResourceKind::Image
                               ? estimate_bytes(resources[r].image)
                               : resources[r].buffer.size;
    groups[g].resources.push_back(r);
    groups[g].size_estimate = std::max(groups[g].size_estimate, bytes);
    group_end[g] = cr.last_use;
  }
  for (AliasGroup& group : groups) {
    if (group.resources.size() < 2) continue;
    for (uint32_t r : group.resources)
      w.out.resources[r].alias_group = static_cast<int32_t>(w.out.alias_groups.size());
    w.out.alias_groups.push_back(std::move(group));
  }
}

}  // namespace skyglass::rg::detail
