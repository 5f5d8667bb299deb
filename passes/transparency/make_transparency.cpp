#include "passes/transparency/make_transparency.hpp"

#include "passes/transparency/forward_transparency.hpp"
#include "passes/transparency/inferred_transparency.hpp"
#include "passes/transparency/list_transparency.hpp"
#include "passes/transparency/wboit_transparency.hpp"

#include <array>
#include <utility>

namespace skyglass::passes {
namespace {

constexpr std::array<std::pair<TransparencyTechnique, std::string_view>, 5> k_names{{
    {TransparencyTechnique::Forward, "forward"},
    {TransparencyTechnique::Wboit, "wboit"},
    {TransparencyTechnique::LinkedList, "linked-list"},
    {TransparencyTechnique::Reference, "reference"},
    {TransparencyTechnique::Inferred, "inferred"},
}};

}  // namespace

std::string_view technique_name(TransparencyTechnique t) {
  for (const auto& [technique, name] : k_names)
    if (technique == t) return name;
  return "unknown";
}

std::optional<TransparencyTechnique> parse_technique(std::string_view name) {
  for (const auto& [technique, n] : k_names)
    if (n == name) return technique;
  return std::nullopt;
}

std::unique_ptr<TransparencyNode> make_transparency(core::Context& ctx, const TransparencySettings& settings) {
  switch (settings.technique) {
    case TransparencyTechnique::Forward: return std::make_unique<ForwardTransparency>(ctx);
    case TransparencyTechnique::Wboit: return std::make_unique<WboitTransparency>(ctx);
    case TransparencyTechnique::LinkedList: return std::make_unique<ListTransparency>(ctx, false, settings);
    case TransparencyTechnique::Reference: return std::make_unique<ListTransparency>(ctx, true, settings);
    case TransparencyTechnique::Inferred: return std::make_unique<InferredTransparency>(ctx, settings);
  }
  return nullptr;
}

}  // namespace skyglass::passes
