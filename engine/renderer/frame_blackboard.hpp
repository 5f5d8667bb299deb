#pragma once
// The typed blackboard through which the frame-composition functions hand each
// other graph handles: a function publishes what it made (put) and later
// functions read what they need (get), by type, so no function holds another's
// state and a missing producer is a message naming the type, not a crash.
//
//   board.put(GbufferOutputs{...});            // add_gbuffer
//   const auto& g = board.get<GbufferOutputs>();  // add_opaque_lighting
//
// One value per type and frame; put() replaces (a later stage may publish a
// newer version, e.g. the radiance after transparency).
#include <any>
#include <map>
#include <stdexcept>
#include <string>
#include <typeindex>
#include <typeinfo>

namespace skyglass::renderer {

class FrameBlackboard {
 public:
  template <class T>
  void put(T value) {
    entries_[std::type_index(typeid(T))] = std::move(value);
  }
  /// The published value of type T; std::logic_error naming T when nothing published one.
  template <class T>
  const T& get() const {
    if (const T* v = find<T>()) return *v;
    throw std::logic_error(std::string("frame blackboard: nothing published a ") + typeid(T).name() +
                           " before it was read (a composition function runs out of order)");
  }
  /// The published value of type T, or null.
  template <class T>
  const T* find() const {
    const auto it = entries_.find(std::type_index(typeid(T)));
    return it == entries_.end() ? nullptr : std::any_cast<T>(&it->second);
  }

 private:
  std::map<std::type_index, std::any> entries_;
};

}  // namespace skyglass::renderer
