#pragma once
// The transparency techniques, registered in one table (technique_registry.cpp):
// each row gives a skyglass::Transparency value its name and the function that
// builds its node. Everything that lists, names, parses or builds techniques (the
// renderer, the CLI, the public API, benchmarks, tests) reads this table, so a
// new technique is its own files in passes/transparency/, its enum value in
// engine/include/skyglass/enums.hpp and one row here.
#include "passes/transparency/transparency.hpp"

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace skyglass::core {
class Context;
}

namespace skyglass::passes {

struct TechniqueEntry {
  Transparency technique;
  std::string_view name;  ///< CLI and statistics name, e.g. "linked-list"
  std::unique_ptr<TransparencyNode> (*make)(core::Context& ctx, const TransparencySettings& settings);
};

/// Every registered technique, in registration order.
std::span<const TechniqueEntry> techniques();
/// "forward|wboit|linked-list|reference|inferred": the names joined by `separator`.
std::string technique_names(std::string_view separator);
/// Builds the node of `settings.technique` (std::invalid_argument for an unregistered value).
std::unique_ptr<TransparencyNode> make_transparency(core::Context& ctx, const TransparencySettings& settings);

}  // namespace skyglass::passes
