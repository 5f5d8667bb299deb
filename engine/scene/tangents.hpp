// Tangent frames for normal mapping: generated for primitives that have no
// TANGENT attribute, cleaned up for those that do. See tangents.cpp for the
// method and the handedness convention.
#pragma once

#include "engine/scene/scene.hpp"

#include <cstdint>
#include <vector>

namespace skyglass::scene {

/// Sets Vertex::tangent of every vertex of a triangle list from UV set
/// `uv_set` (0 = TEXCOORD_0, 1 = TEXCOORD_1). Vertices without usable UV
/// gradients get an arbitrary tangent perpendicular to their normal.
void generate_tangents(std::vector<Vertex>& vertices, const std::vector<uint32_t>& indices, uint32_t uv_set);

/// Makes file-supplied tangents unit length and perpendicular to the normal;
/// w is snapped to +-1.
void orthonormalize_tangents(std::vector<Vertex>& vertices);

}  // namespace skyglass::scene
