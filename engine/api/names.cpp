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

}  // namespace skyglass
