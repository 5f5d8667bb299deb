// Culling. Why: the graph models everything a frame *could* do (debug overlays,
// optional effects); only work whose results leave the frame is worth recording.
// Roots are passes with set_side_effect() and passes that write an imported or
// persistent resource (those are visible outside the frame). Every pass a root
// needs, through read-after-write, write-after-write and run_after() edges, is
// kept; a skipped cached pass needs nothing (its outputs exist already), so the
// walk does not continue past it. Everything not reached is culled.
#include "rendergraph/compile_internal.hpp"

namespace skyglass::rg::detail {

void cull(Work& w) {
  const auto& passes = w.graph.passes();
  const auto& resources = w.graph.resources();
  std::vector<bool> reached(passes.size(), false);
  std::vector<uint32_t> stack;
  for (uint32_t p = 0; p < passes.size(); ++p) {
    bool root = passes[p].side_effect;
    for (const AccessRecord& a : passes[p].accesses)
      root = root || (a.write && resources[a.resource].lifetime != Lifetime::Transient);
    if (root) stack.push_back(p);
  }
  while (!stack.empty()) {
    const uint32_t p = stack.back();
    stack.pop_back();
    if (reached[p]) continue;
    reached[p] = true;
    if (w.fate[p] == Fate::Skipped) continue;
    for (uint32_t pred : w.keep_predecessors[p]) stack.push_back(pred);
  }
  // Report in topological order (name-deterministic, independent of declaration order).
  for (uint32_t p : w.topo) {
    if (!reached[p]) {
      w.fate[p] = Fate::Culled;
      w.out.culled.push_back(p);
    } else if (w.fate[p] == Fate::Skipped) {
      w.out.skipped_cached.push_back(p);
    }
  }
}

}  // namespace skyglass::rg::detail
