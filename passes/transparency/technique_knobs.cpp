#include "passes/transparency/technique_knobs.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace skyglass::passes {
namespace {

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(15);
  s << v;
  return s.str();
}

}  // namespace

std::string knob_allowed_text(const KnobSpec& spec) {
  if (!spec.allowed.empty()) {
    std::string text;
    for (size_t i = 0; i < spec.allowed.size(); ++i) {
      if (i > 0) text += i + 1 == spec.allowed.size() ? " or " : ", ";
      text += number_text(spec.allowed[i]);
    }
    return text;
  }
  return (spec.integer ? "a whole number in " : "in ") + number_text(spec.min) + ".." + number_text(spec.max);
}

std::string knob_value_error(const KnobSpec& spec, double value) {
  const bool listed =
      spec.allowed.empty() || std::find(spec.allowed.begin(), spec.allowed.end(), value) != spec.allowed.end();
  const bool valid = std::isfinite(value) && value >= spec.min && value <= spec.max &&
                     (!spec.integer || value == std::floor(value)) && listed;
  if (valid) return {};
  return std::string(spec.name) + " must be " + knob_allowed_text(spec) + ", not " + number_text(value);
}

double knob(const KnobValues& values, std::span<const KnobSpec> specs, std::string_view name) {
  const auto spec = std::find_if(specs.begin(), specs.end(), [&](const KnobSpec& s) { return s.name == name; });
  if (spec == specs.end())
    throw std::logic_error("transparency knob '" + std::string(name) + "' is not declared by the technique reading it");
  const auto it = values.find(name);
  return it == values.end() ? spec->default_value : it->second;
}

}  // namespace skyglass::passes
