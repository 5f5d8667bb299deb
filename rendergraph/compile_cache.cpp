// Cached passes. Why: precomputations (atmosphere LUTs) cost milliseconds and
// change only when their parameters do, so a pass with set_cache_key(k) is skipped
// while its outputs from an earlier frame are still good:
//   - the context's last key for the pass equals k, and
//   - every persistent resource it writes has contents_valid in the context, and
//   - no cached pass it reads from runs again this frame (a re-run upstream LUT
//     makes a downstream LUT stale even when the downstream key did not change).
// A skipped pass is not executed and gets no barriers; its outputs count as already
// present, so its consumers still run, and passes that only fed it are culled.
//
// A cached pass may write only persistent resources: a transient does not survive
// to the next frame, and an imported one is owned outside the graph, so a skipped
// pass would leave either undefined. That is an IncompatibleUsage error.
#include "rendergraph/compile_internal.hpp"

namespace skyglass::rg::detail {

void check_cached_passes(Work& w) {
  for (const PassNode& pass : w.graph.passes()) {
    if (!pass.cached()) continue;
    for (const AccessRecord& a : pass.accesses) {
      const ResourceNode& r = w.graph.resources()[a.resource];
      if (!a.write || r.lifetime == Lifetime::Persistent) continue;
      w.error(CompileErrorKind::IncompatibleUsage, pass.name, r.name, to_string(a.access),
              "pass " + quoted(pass.name) + ": is cached (set_cache_key) but writes " +
                  to_string(r.lifetime) + " " + to_string(r.kind) + " " + quoted(r.name) + " (" +
                  to_string(a.access) +
                  ") — a skipped pass would leave it undefined; cached passes may write only "
                  "persistent resources (persistent_image/persistent_buffer)",
              a.where);
    }
  }
}

void decide_cached(Work& w) {
  const auto& passes = w.graph.passes();
  const auto& resources = w.graph.resources();
  w.fate.assign(passes.size(), Fate::Executed);
  for (uint32_t p : w.topo) {  // upstream passes are decided first
    const PassNode& pass = passes[p];
    if (!pass.cached()) continue;
    const auto key = w.context.last_cache_keys.find(*pass.cache_id);
    bool skip = key != w.context.last_cache_keys.end() && key->second == pass.cache_key;
    for (const AccessRecord& a : pass.accesses) {
      if (!skip) break;
      const ResourceNode& r = resources[a.resource];
      if (a.write) {
        const auto info = w.context.persistent.find(*r.persistent_id);
        skip = info != w.context.persistent.end() && info->second.contents_valid;
      } else if (a.version >= 1) {
        const uint32_t producer = r.producers[a.version - 1];
        skip = !passes[producer].cached() || w.fate[producer] == Fate::Skipped;
      }
    }
    if (skip) w.fate[p] = Fate::Skipped;
  }
}

}  // namespace skyglass::rg::detail
