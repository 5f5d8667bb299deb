#pragma once
// A transparency technique's knobs: each technique declares its own in a table
// of KnobSpec (name, meaning, default, range), and everything above the
// technique (the public EngineOptions, the CLI's flags and help, the benchmarks)
// handles knobs generically by name through the registration table
// (technique_registry.hpp). So a new technique adds its knobs in its own file
// and no settings struct outside passes/transparency/ learns of them.
//
// A knob name is spelled like a CLI flag without the dashes ("list-depth");
// techniques that share a knob (linked-list and reference) declare the same spec.
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>

namespace skyglass::passes {

struct KnobSpec {
  std::string_view name;  ///< "list-depth": the CLI flag --list-depth and the EngineOptions key
  std::string_view help;  ///< one line for --help and the API's knob listing
  double default_value = 0.0;
  double min = 0.0, max = 0.0;  ///< inclusive range
  bool integer = false;         ///< the value must be a whole number
  /// When not empty, the only values allowed (within min..max).
  std::span<const double> allowed = {};
};

/// Knob values by name. A knob a technique declares but the map lacks takes its default.
using KnobValues = std::map<std::string, double, std::less<>>;

/// Why `value` is not a valid `spec` value ("must be 8, 16 or 32, not 7"); empty when valid.
std::string knob_value_error(const KnobSpec& spec, double value);

/// The value of knob `name` in `values`, or the spec's default; the resolved values
/// a technique's factory receives hold every knob it declares, so this never falls back
/// there. Throws std::logic_error when `specs` lacks `name` (a technique reading a knob
/// it did not declare).
double knob(const KnobValues& values, std::span<const KnobSpec> specs, std::string_view name);

/// "8, 16 or 32" / "in 1..1024" / "0 or 1": the allowed values for messages and help.
std::string knob_allowed_text(const KnobSpec& spec);

}  // namespace skyglass::passes
