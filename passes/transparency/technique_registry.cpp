#include "passes/transparency/technique_registry.hpp"

#include "passes/transparency/forward_transparency.hpp"
#include "passes/transparency/inferred_transparency.hpp"
#include "passes/transparency/list_transparency.hpp"
#include "passes/transparency/wboit_transparency.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace skyglass::passes {
namespace {

template <class Node>
std::unique_ptr<TransparencyNode> make_plain(core::Context& ctx, const KnobValues&) {
  return std::make_unique<Node>(ctx);
}
template <bool Reference>
std::unique_ptr<TransparencyNode> make_list(core::Context& ctx, const KnobValues& k) {
  return std::make_unique<ListTransparency>(ctx, Reference, ListSettings::from(k, Reference));
}
std::unique_ptr<TransparencyNode> make_inferred(core::Context& ctx, const KnobValues& k) {
  return std::make_unique<InferredTransparency>(ctx, k);
}

// The registration: one row per technique. A function-local table, so that it
// is built on first use even from another translation unit's static initializer.
std::span<const TechniqueEntry> registration() {
  static const std::array table{
      TechniqueEntry{Transparency::Forward, "forward", {}, make_plain<ForwardTransparency>},
      TechniqueEntry{Transparency::Wboit, "wboit", {}, make_plain<WboitTransparency>},
      TechniqueEntry{Transparency::LinkedList, "linked-list", list_knobs(false), make_list<false>},
      TechniqueEntry{Transparency::Reference, "reference", list_knobs(true), make_list<true>},
      TechniqueEntry{Transparency::Inferred, "inferred", inferred_knobs(), make_inferred},
  };
  return table;
}

}  // namespace

std::span<const TechniqueEntry> techniques() {
  return registration();
}

const TechniqueEntry& technique_entry(Transparency t) {
  for (const TechniqueEntry& e : registration())
    if (e.technique == t) return e;
  throw std::invalid_argument("transparency technique " + std::to_string(int(t)) +
                              " is not registered (passes/transparency/technique_registry.cpp)");
}

std::string technique_names(std::string_view separator) {
  std::string names;
  for (const TechniqueEntry& e : registration()) {
    if (!names.empty()) names += separator;
    names += e.name;
  }
  return names;
}

std::string_view technique_name(Transparency t) {
  for (const TechniqueEntry& e : registration())
    if (e.technique == t) return e.name;
  return "unknown";
}

std::optional<Transparency> parse_technique(std::string_view name) {
  for (const TechniqueEntry& e : registration())
    if (e.name == name) return e.technique;
  return std::nullopt;
}

std::vector<RegisteredKnob> registered_knobs() {
  std::vector<RegisteredKnob> knobs;
  for (const TechniqueEntry& e : registration())
    for (const KnobSpec& spec : e.knobs) {
      const auto known =
          std::find_if(knobs.begin(), knobs.end(), [&](const RegisteredKnob& k) { return k.spec.name == spec.name; });
      if (known == knobs.end())
        knobs.push_back({spec, {e.technique}});
      else
        known->techniques.push_back(e.technique);
    }
  return knobs;
}

KnobValues resolve_knobs(Transparency technique, const KnobValues& given) {
  const std::vector<RegisteredKnob> known = registered_knobs();
  for (const auto& entry : given) {
    // Not a structured binding: clang 14 cannot capture one in the lambda below.
    const std::string& name = entry.first;
    const double value = entry.second;
    const auto k =
        std::find_if(known.begin(), known.end(), [&](const RegisteredKnob& r) { return r.spec.name == name; });
    if (k == known.end()) {
      std::string list;
      for (const RegisteredKnob& r : known) list += (list.empty() ? "" : ", ") + std::string(r.spec.name);
      throw std::invalid_argument("unknown transparency knob '" + name + "'; the knobs are " + list);
    }
    if (const std::string error = knob_value_error(k->spec, value); !error.empty())
      throw std::invalid_argument("transparency knob " + error);
  }
  KnobValues resolved;
  for (const KnobSpec& spec : technique_entry(technique).knobs) {
    const auto it = given.find(spec.name);
    resolved.emplace(std::string(spec.name), it == given.end() ? spec.default_value : it->second);
  }
  return resolved;
}

std::unique_ptr<TransparencyNode> make_transparency(core::Context& ctx, const TransparencySettings& settings) {
  const TechniqueEntry& entry = technique_entry(settings.technique);
  return entry.make(ctx, resolve_knobs(settings.technique, settings.knobs));
}

}  // namespace skyglass::passes
