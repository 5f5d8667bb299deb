// Scheduling: turns versioned accesses into dependency edges and a topological
// order. Why: passes are declared in whatever order the renderer finds convenient;
// execution order must follow only the data, and must not change when independent
// passes are declared in another order (so barriers, dumps and golden tests are
// stable). Among passes that are ready at the same time, the one whose NAME sorts
// first runs first; names are unique, so the order is a function of the graph alone.
//
// Edges (r = a resource, v = a version of it):
//   writer of v   → every reader of v          (read after write; keeps the writer)
//   writer of v   → writer of v+1              (write after write; keeps the writer)
//   reader of v   → writer of v+1              (write after read; ordering only)
//   run_after(X)  : X → the pass               (keeps X)
#include "rendergraph/compile_internal.hpp"

#include <algorithm>

namespace skyglass::rg::detail {
namespace {

void add_edge(Work& w, uint32_t from, uint32_t to, bool keep) {
  if (from == to) return;  // a pass reading and writing one resource orders against itself
  w.successors[from].push_back(to);
  if (keep) w.keep_predecessors[to].push_back(from);
}

void unique_sorted(std::vector<uint32_t>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

/// Kahn's algorithm over `nodes` with `succ` edges, choosing the ready pass with
/// the smallest name. Returns the order; nodes left over lie on or behind a cycle.
std::vector<uint32_t> kahn(const Work& w, const std::vector<bool>& in_set,
                           const std::vector<std::vector<uint32_t>>& succ) {
  const auto& passes = w.graph.passes();
  std::vector<uint32_t> indegree(passes.size(), 0);
  for (uint32_t p = 0; p < passes.size(); ++p)
    if (in_set[p])
      for (uint32_t s : succ[p])
        if (in_set[s]) ++indegree[s];
  std::vector<uint32_t> ready, order;
  for (uint32_t p = 0; p < passes.size(); ++p)
    if (in_set[p] && indegree[p] == 0) ready.push_back(p);
  while (!ready.empty()) {
    auto next = std::min_element(ready.begin(), ready.end(), [&](uint32_t a, uint32_t b) {
      return passes[a].name < passes[b].name;
    });
    const uint32_t p = *next;
    ready.erase(next);
    order.push_back(p);
    for (uint32_t s : succ[p])
      if (in_set[s] && --indegree[s] == 0) ready.push_back(s);
  }
  return order;
}

/// Reports one cycle among `left` (passes Kahn could not order) and removes its
/// passes from `left`. Every pass in `left` has a predecessor in `left`, so walking
/// predecessors from any of them must come back around.
void report_cycle(Work& w, std::vector<bool>& left) {
  const auto& passes = w.graph.passes();
  std::vector<std::vector<uint32_t>> preds(passes.size());
  for (uint32_t p = 0; p < passes.size(); ++p)
    if (left[p])
      for (uint32_t s : w.successors[p])
        if (left[s]) preds[s].push_back(p);
  uint32_t start = ImageHandle::k_invalid;
  for (uint32_t p = 0; p < passes.size(); ++p)
    if (left[p] && (start == ImageHandle::k_invalid || passes[p].name < passes[start].name))
      start = p;
  std::vector<uint32_t> walk;
  std::vector<int> seen_at(passes.size(), -1);
  uint32_t p = start;
  while (seen_at[p] < 0) {
    seen_at[p] = static_cast<int>(walk.size());
    walk.push_back(p);
    p = *std::min_element(preds[p].begin(), preds[p].end(), [&](uint32_t a, uint32_t b) {
      return passes[a].name < passes[b].name;
    });
  }
  std::vector<uint32_t> cycle(walk.begin() + seen_at[p], walk.end());
  std::reverse(cycle.begin(), cycle.end());  // predecessors were walked: make it forward
  // Start the cycle at its smallest name so the message does not depend on the walk.
  std::rotate(cycle.begin(), std::min_element(cycle.begin(), cycle.end(), [&](uint32_t a, uint32_t b) {
                return passes[a].name < passes[b].name;
              }), cycle.end());
  std::string chain;
  for (uint32_t c : cycle) chain += quoted(passes[c].name) + " -> ";
  chain += quoted(passes[cycle.front()].name);
  // Point at a run_after() on the cycle if there is one: that is the edge to remove.
  SourceLocation where = passes[cycle.front()].where;
  bool found = false;
  for (size_t i = 0; i < cycle.size() && !found; ++i) {
    const uint32_t to = cycle[(i + 1) % cycle.size()];
    const std::vector<std::string>& names = passes[to].run_after;
    for (size_t k = 0; k < names.size() && !found; ++k) {
      if (names[k] != passes[cycle[i]].name || k >= passes[to].run_after_where.size()) continue;
      where = passes[to].run_after_where[k];
      found = true;
    }
  }
  w.error(CompileErrorKind::Cycle, passes[cycle.front()].name, "", "",
          "pass " + quoted(passes[cycle.front()].name) + ": passes form a cycle " + chain +
              " — remove a run_after() edge, or split a pass that reads a version it also "
              "overwrites",
          where);
  for (uint32_t c : cycle) left[c] = false;
}

}  // namespace

void schedule(Work& w) {
  const auto& passes = w.graph.passes();
  const auto& resources = w.graph.resources();
  w.successors.assign(passes.size(), {});
  w.keep_predecessors.assign(passes.size(), {});
  for (uint32_t p = 0; p < passes.size(); ++p) {
    for (const AccessRecord& a : passes[p].accesses) {
      const ResourceNode& r = resources[a.resource];
      if (a.write) {
        if (a.version >= 2) add_edge(w, r.producers[a.version - 2], p, true);
      } else {
        if (a.version >= 1) add_edge(w, r.producers[a.version - 1], p, true);
        if (a.version < r.producers.size()) add_edge(w, p, r.producers[a.version], false);
      }
    }
    for (uint32_t target : w.run_after[p]) add_edge(w, target, p, true);
  }
  for (auto& s : w.successors) unique_sorted(s);
  for (auto& k : w.keep_predecessors) unique_sorted(k);

  std::vector<bool> left(passes.size(), true);
  w.topo = kahn(w, left, w.successors);
  if (w.topo.size() == passes.size()) return;
  for (uint32_t p : w.topo) left[p] = false;
  // Report every independent cycle: remove one, drop what that frees, repeat.
  while (std::find(left.begin(), left.end(), true) != left.end()) {
    report_cycle(w, left);
    for (uint32_t p : kahn(w, left, w.successors)) left[p] = false;
  }
}

void order_executed(Work& w) {
  // Orders only the passes that execute. An edge a → b holds between two executed
  // passes when b is reachable from a in the full graph: a culled or skipped pass
  // in between no longer runs, but the hazard it stood between remains.
  const auto& passes = w.graph.passes();
  std::vector<bool> executed(passes.size(), false);
  for (uint32_t p = 0; p < passes.size(); ++p) executed[p] = w.fate[p] == Fate::Executed;
  std::vector<std::vector<uint32_t>> reach(passes.size());
  for (uint32_t a = 0; a < passes.size(); ++a) {
    if (!executed[a]) continue;
    std::vector<bool> seen(passes.size(), false);
    std::vector<uint32_t> stack = w.successors[a];
    while (!stack.empty()) {
      const uint32_t n = stack.back();
      stack.pop_back();
      if (seen[n]) continue;
      seen[n] = true;
      if (executed[n]) reach[a].push_back(n);
      for (uint32_t s : w.successors[n]) stack.push_back(s);
    }
  }
  w.order = kahn(w, executed, reach);
}

}  // namespace skyglass::rg::detail
