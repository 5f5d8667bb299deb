#include "passes/transparency/transparency.hpp"

#include <stdexcept>

namespace skyglass::passes {

double TransparencyStats::figure(std::string_view name) const {
  const auto it = figures.find(name);
  if (it == figures.end())
    throw std::out_of_range("transparency technique '" + technique + "' reports no figure '" + std::string(name) + "'");
  return it->second;
}

}  // namespace skyglass::passes
