// The compiler driver: runs the stages in order and aggregates their errors.
// Why a driver with a shared Work state: every stage can fail independently, and a
// user fixing a graph wants every problem in one run, so each validating stage
// runs even when an earlier one found errors; only the stages that produce output
// (allocation, barriers) need a valid graph, and they run only when there is one.
#include "rendergraph/compile_internal.hpp"

namespace skyglass::rg {

CompileResult compile(const RenderGraph& graph, const CompileContext& context) {
  detail::Work w{graph, context, {}, {}, {}, {}, {}, {}, {}, {}, {}};
  for (const DeclarationError& e : graph.declaration_errors())
    w.errors.push_back(CompileError{e.kind, e.pass, e.resource, e.access, e.where, e.message});

  detail::validate_accesses(w);
  detail::check_cached_passes(w);
  detail::schedule(w);
  CompileResult result;
  const bool ordered = w.topo.size() == graph.passes().size();
  if (ordered) {  // caching and culling need an acyclic graph
    detail::decide_cached(w);
    detail::cull(w);
    detail::order_executed(w);
  }
  if (!w.errors.empty()) {
    result.errors = std::move(w.errors);
    return result;
  }
  detail::allocate(w);
  detail::derive_barriers(w);
  result.graph = std::move(w.out);
  return result;
}

}  // namespace skyglass::rg
