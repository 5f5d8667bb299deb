// Validation that needs the whole graph, not just one declaring call. Why: a pass
// may touch one resource several times (depth test + sample), and only the merged
// need tells whether one layout serves them all; a transient read before any write
// and a run_after() naming a later-declared pass are only visible once setup is done.
#include "rendergraph/access_info.hpp"
#include "rendergraph/compile_internal.hpp"

namespace skyglass::rg::detail {

namespace {

void merge_pass(Work& w, uint32_t pass_index) {
  const PassNode& pass = w.graph.passes()[pass_index];
  std::vector<Requirement>& reqs = w.requirements[pass_index];
  std::vector<const AccessRecord*> first_access;  // same index as reqs, for messages
  for (const AccessRecord& a : pass.accesses) {
    const ResourceNode& r = w.graph.resources()[a.resource];
    const VkFormat format = r.kind == ResourceKind::Image ? r.image.format : VK_FORMAT_UNDEFINED;
    AccessInfo info = access_info(a.access, a.stages, pass.type, format);
    if (r.kind == ResourceKind::Buffer) info.layout = VK_IMAGE_LAYOUT_UNDEFINED;  // buffers have none
    size_t i = 0;
    while (i < reqs.size() && reqs[i].resource != a.resource) ++i;
    if (i == reqs.size()) {
      reqs.push_back(Requirement{a.resource, a.kind, {info.stages, info.access, info.layout},
                                 a.write, info.image_usage, info.buffer_usage});
      first_access.push_back(&a);
      continue;
    }
    Requirement& req = reqs[i];
    if (req.state.layout != info.layout) {
      const AccessRecord& first = *first_access[i];
      w.error(CompileErrorKind::IncompatibleUsage, pass.name, r.name, to_string(a.access),
              "pass " + quoted(pass.name) + ": uses image " + quoted(r.name) + " as " +
                  to_string(first.access) + " (" + layout_name(req.state.layout) + ") and as " +
                  to_string(a.access) + " (" + layout_name(info.layout) +
                  ") — an image has one layout during a pass; split the pass or copy the image",
              a.where);
      continue;
    }
    req.state.stages |= info.stages;
    req.state.access |= info.access;
    req.write = req.write || a.write;
    req.image_usage |= info.image_usage;
    req.buffer_usage |= info.buffer_usage;
  }
}

}  // namespace

void validate_accesses(Work& w) {
  const auto& passes = w.graph.passes();
  w.requirements.assign(passes.size(), {});
  w.run_after.assign(passes.size(), {});
  for (uint32_t p = 0; p < passes.size(); ++p) {
    merge_pass(w, p);
    const PassNode& pass = passes[p];
    // A transient starts undefined: reading version 0 reads garbage.
    for (const AccessRecord& a : pass.accesses) {
      const ResourceNode& r = w.graph.resources()[a.resource];
      if (a.write || a.version != 0 || r.lifetime != Lifetime::Transient) continue;
      w.error(CompileErrorKind::ReadBeforeWrite, pass.name, r.name, to_string(a.access),
              "pass " + quoted(pass.name) + ": reads transient " + to_string(r.kind) + " " +
                  quoted(r.name) + " (" + to_string(a.access) +
                  ") before any pass wrote it — a transient starts undefined each frame; write "
                  "(or clear) it first, or make it persistent",
              a.where);
    }
    for (size_t i = 0; i < pass.run_after.size(); ++i) {
      const uint32_t target = w.graph.find_pass(pass.run_after[i]);
      const SourceLocation where =
          i < pass.run_after_where.size() ? pass.run_after_where[i] : pass.where;
      if (target == ImageHandle::k_invalid) {
        w.error(CompileErrorKind::UnknownPass, pass.name, "", "",
                "pass " + quoted(pass.name) + ": run_after(" + quoted(pass.run_after[i]) +
                    ") names no pass in this graph — check the spelling, or declare that pass",
                where);
      } else if (target == p) {
        w.error(CompileErrorKind::Cycle, pass.name, "", "",
                "pass " + quoted(pass.name) + ": run_after(" + quoted(pass.run_after[i]) +
                    ") makes the pass wait for itself — remove it",
                where);
      } else {
        w.run_after[p].push_back(target);
      }
    }
  }
}

}  // namespace skyglass::rg::detail
