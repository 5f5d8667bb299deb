#include "passes/transparency/technique_registry.hpp"

#include "passes/transparency/forward_transparency.hpp"
#include "passes/transparency/inferred_transparency.hpp"
#include "passes/transparency/list_transparency.hpp"
#include "passes/transparency/wboit_transparency.hpp"

#include <array>
#include <stdexcept>

namespace skyglass::passes {
namespace {

template <class Node>
std::unique_ptr<TransparencyNode> make_plain(core::Context& ctx, const TransparencySettings&) {
  return std::make_unique<Node>(ctx);
}
template <bool Reference>
std::unique_ptr<TransparencyNode> make_list(core::Context& ctx, const TransparencySettings& s) {
  return std::make_unique<ListTransparency>(ctx, Reference, s);
}
std::unique_ptr<TransparencyNode> make_inferred(core::Context& ctx, const TransparencySettings& s) {
  return std::make_unique<InferredTransparency>(ctx, s);
}

// The registration: one row per technique.
constexpr std::array k_techniques{
    TechniqueEntry{Transparency::Forward, "forward", make_plain<ForwardTransparency>},
    TechniqueEntry{Transparency::Wboit, "wboit", make_plain<WboitTransparency>},
    TechniqueEntry{Transparency::LinkedList, "linked-list", make_list<false>},
    TechniqueEntry{Transparency::Reference, "reference", make_list<true>},
    TechniqueEntry{Transparency::Inferred, "inferred", make_inferred},
};

}  // namespace

std::span<const TechniqueEntry> techniques() {
  return k_techniques;
}

std::string technique_names(std::string_view separator) {
  std::string names;
  for (const TechniqueEntry& e : k_techniques) {
    if (!names.empty()) names += separator;
    names += e.name;
  }
  return names;
}

std::string_view technique_name(Transparency t) {
  for (const TechniqueEntry& e : k_techniques)
    if (e.technique == t) return e.name;
  return "unknown";
}

std::optional<Transparency> parse_technique(std::string_view name) {
  for (const TechniqueEntry& e : k_techniques)
    if (e.name == name) return e.technique;
  return std::nullopt;
}

std::unique_ptr<TransparencyNode> make_transparency(core::Context& ctx, const TransparencySettings& settings) {
  for (const TechniqueEntry& e : k_techniques)
    if (e.technique == settings.technique) return e.make(ctx, settings);
  throw std::invalid_argument("transparency technique " + std::to_string(int(settings.technique)) +
                              " is not registered (passes/transparency/technique_registry.cpp)");
}

}  // namespace skyglass::passes
