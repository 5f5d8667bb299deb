// Private to skyglass_scene: reads glTF accessors with every range checked.
// glTF files are untrusted input; an accessor is an (offset, stride, count)
// triple into a buffer, so each one is checked against its buffer view and
// buffer before a single byte is read.
#pragma once

#include "engine/scene/gltf_context.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace skyglass::scene::gltf {

/// The decoded elements of an accessor, sparse substitution applied.
struct AccessorData {
  std::size_t count = 0;       ///< elements
  int components = 0;          ///< per element (VEC3 = 3)
  std::vector<double> values;  ///< count * components; doubles hold u32 exactly
};

/// Reads accessor `index`. `components` is the required number per element
/// (the glTF type must match); integer components are converted as the spec
/// says (normalized ones to [0,1] or [-1,1]). `user` names the referrer in
/// error messages, e.g. "mesh 'wheel' primitive 0 attribute POSITION".
AccessorData read_accessor(const Context& ctx, int index, int components, const std::string& user);

/// Reads an index accessor: SCALAR of unsigned byte/short/int.
std::vector<uint32_t> read_indices(const Context& ctx, int index, const std::string& user);

}  // namespace skyglass::scene::gltf
