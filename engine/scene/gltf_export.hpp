#pragma once
// Writes a Scene's untextured geometry as one self-contained glTF 2.0 file
// (buffer embedded as a data URI): positions, normals and indices of every
// primitive, the factors, alpha mode, double-sidedness and KHR_materials_unlit
// of every material, one node per draw with its world matrix. What procedural
// scenes (layer stacks, generated test geometry) need to reach the public
// Engine, which loads files. Base colour factors are written as they are, HDR
// included: Skyglass's loader keeps them; other viewers may clamp to [0, 1].
#include "engine/scene/scene.hpp"

#include <filesystem>

namespace skyglass::scene {

/// Writes `scene` to `path` (.gltf). Throws std::invalid_argument for a scene
/// with textures (not written) and std::runtime_error naming the path when it
/// cannot be written. UVs, tangents and vertex colours are not written.
void write_untextured_gltf(const Scene& scene, const std::filesystem::path& path);

}  // namespace skyglass::scene
