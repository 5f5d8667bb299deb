#pragma once
// The transparency techniques, registered in one table (technique_registry.cpp):
// each row gives a skyglass::Transparency value its name, its knobs (a KnobSpec
// table the technique declares in its own file) and the function that builds its
// node. Everything that lists, names, parses, configures or builds techniques
// (the renderer, the CLI's flags and help, the public API, benchmarks, tests)
// reads this table, so a new technique is its own files in passes/transparency/
// (with its shaders in shaders/transparency/), its enum value in
// engine/include/skyglass/enums.hpp and one row here (docs/ARCHITECTURE.md,
// "How to add a transparency technique").
#include "passes/transparency/technique_knobs.hpp"
#include "passes/transparency/transparency.hpp"

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace skyglass::core {
class Context;
}

namespace skyglass::passes {

struct TechniqueEntry {
  Transparency technique;
  std::string_view name;  ///< CLI and statistics name, e.g. "linked-list"
  std::span<const KnobSpec> knobs;  ///< the knobs the technique reads (may be empty)
  /// Builds the node from resolved knobs: every knob of `knobs`, each valid.
  std::unique_ptr<TransparencyNode> (*make)(core::Context& ctx, const KnobValues& knobs);
};

/// Every registered technique, in registration order.
std::span<const TechniqueEntry> techniques();
/// The row of `t`; std::invalid_argument for an unregistered value.
const TechniqueEntry& technique_entry(Transparency t);
/// "forward|wboit|linked-list|reference|inferred": the names joined by `separator`.
std::string technique_names(std::string_view separator);

/// A knob with the techniques that declare it (each declares the same spec).
struct RegisteredKnob {
  KnobSpec spec;
  std::vector<Transparency> techniques;
};
/// Every knob of every technique, once per name, in registration order.
std::vector<RegisteredKnob> registered_knobs();

/// The knobs `technique` reads: each of its KnobSpecs with the value `given`
/// holds or its default. Every name in `given` must be a registered knob
/// holding a value its spec allows, or std::invalid_argument says which and what
/// is allowed; knobs of other techniques are checked and then left out.
KnobValues resolve_knobs(Transparency technique, const KnobValues& given);

/// Builds the node of `settings.technique` from its resolved knobs
/// (std::invalid_argument for an unregistered value or a bad knob).
std::unique_ptr<TransparencyNode> make_transparency(core::Context& ctx, const TransparencySettings& settings);

}  // namespace skyglass::passes
