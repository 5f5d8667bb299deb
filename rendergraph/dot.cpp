// Graphviz dump of a compiled graph. Why: a frame graph is easier to debug as a
// picture (what was culled, what was skipped, how long each transient lives) than
// as a list. The output is deterministic and, because nodes are named and sorted by
// pass and resource names, independent of the order the passes were declared in.
//   passes:    boxes, "N: name" in execution order; culled dashed, skipped cached dotted;
//              a conditional pass (conditional_on) is double-framed and names its predicate
//   resources: ellipses, "name\nlifetime [first..last]\nversions v0..vN"; unused dashed
//   edges:     pass -> resource for writes, resource -> pass for reads
#include "rendergraph/compile_internal.hpp"

#include <algorithm>

namespace skyglass::rg {
namespace {

/// Escapes a string for a double-quoted DOT identifier or label.
std::string escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
}

std::string pass_id(const PassNode& p) { return "\"pass:" + escape(p.name) + "\""; }
std::string resource_id(const ResourceNode& r) { return "\"res:" + escape(r.name) + "\""; }

/// A conditional pass is double-framed, and its label names the predicate.
std::string condition_style(const PassNode& p) { return p.conditional() ? ", peripheries=2" : ""; }
std::string condition_label(const PassNode& p, const std::vector<ResourceNode>& nodes) {
  if (!p.conditional()) return "";
  return "\\nif " + escape(nodes[p.condition].name) +
         (p.condition_offset ? "[" + std::to_string(p.condition_offset) + "]" : std::string()) + " != 0";
}

}  // namespace

std::string CompiledGraph::to_dot(const RenderGraph& graph) const {
  const auto& passes = graph.passes();
  const auto& nodes = graph.resources();
  std::string out = "digraph rendergraph {\n  rankdir=LR;\n  node [fontname=\"Helvetica\"];\n";

  std::vector<uint32_t> pass_list;
  for (size_t i = 0; i < order.size(); ++i) {
    const PassNode& p = passes[order[i].pass];
    pass_list.push_back(order[i].pass);
    out += "  " + pass_id(p) + " [shape=box" + condition_style(p) + ", label=\"" + std::to_string(i) +
           ": " + escape(p.name) + condition_label(p, nodes) + "\"];\n";
  }
  for (uint32_t s : skipped_cached) {
    pass_list.push_back(s);
    out += "  " + pass_id(passes[s]) + " [shape=box, style=dotted, label=\"" +
           escape(passes[s].name) + "\\n(cached, skipped)\"];\n";
  }
  for (uint32_t c : culled) {
    pass_list.push_back(c);
    out += "  " + pass_id(passes[c]) + " [shape=box, style=dashed, label=\"" +
           escape(passes[c].name) + "\\n(culled)\"];\n";
  }

  std::vector<uint32_t> by_name(nodes.size());
  for (uint32_t r = 0; r < nodes.size(); ++r) by_name[r] = r;
  std::sort(by_name.begin(), by_name.end(),
            [&](uint32_t a, uint32_t b) { return nodes[a].name < nodes[b].name; });
  for (uint32_t r : by_name) {
    const ResourceNode& n = nodes[r];
    const CompiledResource* cr = r < resources.size() ? &resources[r] : nullptr;
    std::string label = escape(n.name) + "\\n" + to_string(n.lifetime) + " ";
    if (cr != nullptr && cr->used)
      label += "[" + std::to_string(cr->first_use) + ".." + std::to_string(cr->last_use) + "]";
    else
      label += "(unused)";
    label += "\\nversions v0..v" + std::to_string(n.version);
    if (cr != nullptr && cr->alias_group >= 0)
      label += "\\nalias group " + std::to_string(cr->alias_group);
    out += "  " + resource_id(n) + " [shape=ellipse" +
           (cr != nullptr && cr->used ? "" : ", style=dashed") + ", label=\"" + label + "\"];\n";
  }

  for (uint32_t p : pass_list) {
    for (const AccessRecord& a : passes[p].accesses) {
      const std::string label =
          " [label=\"" + std::string(to_string(a.access)) + " v" + std::to_string(a.version) + "\"]";
      if (a.write)
        out += "  " + pass_id(passes[p]) + " -> " + resource_id(nodes[a.resource]) + label + ";\n";
      else
        out += "  " + resource_id(nodes[a.resource]) + " -> " + pass_id(passes[p]) + label + ";\n";
    }
  }
  out += "}\n";
  return out;
}

}  // namespace skyglass::rg
