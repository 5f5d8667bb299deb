#pragma once
// Splitting of very large triangles before upload. A rasterizer interpolates
// depth from a plane equation set up in single precision at the triangle's
// (clipped) vertices; for a triangle kilometres across that crosses the near
// plane those vertices lie far outside the screen and the plane's value at a
// pixel loses centimetres to metres: a 40 km ground quad of two triangles was
// depth-tested as if 0.61 m too high at 50-250 m on lavapipe, hiding the base
// of what stood on it (docs/raster-fidelity.md). Keeping every triangle's world-space edges below a
// bound keeps the set-up well conditioned on every rasterizer.
#include "engine/scene/scene.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace skyglass::scene {

/// The default bound on a triangle's longest world-space edge, in metres: a
/// 40 km square becomes 2 x 256^2 triangles (its 56.6 km diagonal over 256 is
/// 221 m). An 800 m quad of two triangles, 1.1 km diagonal, was already right.
inline constexpr float k_max_triangle_edge_m = 400.0f;

/// Whether some drawn triangle's longest edge, scaled by its draws' transforms,
/// exceeds `max_edge_m`.
bool has_large_triangles(const Scene& scene, float max_edge_m = k_max_triangle_edge_m);

/// A scene's geometry after split_large_triangles(): its vertex and index
/// arrays and its primitives (same order, ranges into the new arrays).
struct SplitGeometry {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<Primitive> primitives;
  size_t triangles_split = 0;
};

/// The scene's geometry with every triangle whose longest world-space edge
/// (through the largest scale of the draws that use its primitive) exceeds
/// `max_edge_m` split into n^2 triangles of a regular barycentric grid, n a
/// power of two, every vertex attribute interpolated linearly (normals and
/// tangents renormalised); winding, materials and bounds are kept. nullopt
/// when no triangle is that large: the scene's own arrays serve as they are.
/// Two triangles that share an edge and whose longest edges round to the same
/// n (the two halves of a quad) stay watertight; otherwise the finer side's
/// extra vertices lie exactly on the coarser side's edge.
std::optional<SplitGeometry> split_large_triangles(const Scene& scene, float max_edge_m = k_max_triangle_edge_m);

}  // namespace skyglass::scene
