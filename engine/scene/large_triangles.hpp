#pragma once
// Splitting of very large triangles before upload. A rasterizer interpolates
// depth and attributes from plane equations set up in single precision at the
// triangle's (clipped) vertices; for a triangle kilometres across that crosses
// the near plane those vertices lie far outside the screen and the plane's
// value at a pixel loses centimetres to metres: a 40 km ground quad of two
// triangles was drawn 0.61 m too high at 50-250 m on lavapipe
// (docs/raster-fidelity.md). Keeping every triangle's world-space edges below a
// bound keeps the set-up well conditioned on every rasterizer.
#include "engine/scene/scene.hpp"

#include <cstddef>

namespace skyglass::scene {

/// The default bound on a triangle's longest world-space edge, in metres: a
/// 40 km quad becomes 2 x 128^2 triangles of 312 m (an 800 m quad of two
/// triangles measured right to 0.3 of the 1 cm / 100 m distance target).
inline constexpr float k_max_triangle_edge_m = 400.0f;

/// Whether some drawn triangle's longest edge, scaled by its draws' transforms,
/// exceeds `max_edge_m`.
bool has_large_triangles(const Scene& scene, float max_edge_m = k_max_triangle_edge_m);

/// Splits every triangle whose longest world-space edge (through the largest
/// scale of the draws that use its primitive) exceeds `max_edge_m` into n^2
/// triangles of a regular barycentric grid, n a power of two, with every vertex
/// attribute interpolated linearly (normals and tangents renormalised). Winding,
/// materials, draws and bounds are kept. Two triangles that share an edge and
/// whose longest edges round to the same n (the two halves of a quad) stay
/// watertight; otherwise the finer side's extra vertices lie exactly on the
/// coarser side's edge. Returns the number of triangles split.
size_t split_large_triangles(Scene& scene, float max_edge_m = k_max_triangle_edge_m);

}  // namespace skyglass::scene
