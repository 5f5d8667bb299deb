// The public names of the vocabulary enums, read from the engine's own tables.
#include "passes/transparency/technique_registry.hpp"
#include "skyglass/types.hpp"

namespace skyglass {

const char* transparency_name(Transparency technique) noexcept {
  // The registry's names are string literals, so data() is null-terminated.
  return passes::technique_name(technique).data();
}

std::optional<Transparency> transparency_from_name(const std::string& name) {
  return passes::parse_technique(name);
}

std::vector<Transparency> transparency_techniques() {
  std::vector<Transparency> out;
  for (const passes::TechniqueEntry& e : passes::techniques()) out.push_back(e.technique);
  return out;
}

std::vector<TransparencyKnob> transparency_knobs() {
  std::vector<TransparencyKnob> out;
  for (const passes::RegisteredKnob& k : passes::registered_knobs()) {
    TransparencyKnob knob;
    knob.name = k.spec.name;
    knob.help = k.spec.help;
    knob.default_value = k.spec.default_value;
    knob.min = k.spec.min;
    knob.max = k.spec.max;
    knob.integer = k.spec.integer;
    knob.allowed.assign(k.spec.allowed.begin(), k.spec.allowed.end());
    knob.techniques = k.techniques;
    out.push_back(std::move(knob));
  }
  return out;
}

}  // namespace skyglass
