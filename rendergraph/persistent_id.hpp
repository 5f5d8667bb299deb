#pragma once
// The identity of what the graph keeps from one frame to the next: a persistent
// resource (a LUT) and a cached pass (its last key). Within a frame everything
// is a typed handle; across frames the executor's pool and the compile context
// find these again by PersistentId. It is a type of its own, made explicitly,
// so that a pass label, a transient's name or any other string cannot be used
// where a cross-frame identity is meant (nor index the pool), and the code that
// owns such resources spells each id in one place (for the atmosphere,
// passes/atmosphere/precomputation_names.hpp).
#include <compare>
#include <stdexcept>
#include <string>
#include <utility>

namespace skyglass::rg {

class PersistentId {
 public:
  /// std::invalid_argument for an empty name.
  explicit PersistentId(std::string name) : name_(std::move(name)) {
    if (name_.empty()) throw std::invalid_argument("rg::PersistentId: the name must not be empty");
  }

  /// The name for messages, graph dumps, disk caches and resource labels.
  const std::string& name() const { return name_; }

  friend auto operator<=>(const PersistentId&, const PersistentId&) = default;
  friend bool operator==(const PersistentId&, const PersistentId&) = default;

 private:
  std::string name_;
};

}  // namespace skyglass::rg
