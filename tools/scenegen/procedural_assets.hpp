#pragma once
// The generated models the test scenes need and no licensed asset provides:
// alpha-textured foliage cards on a trunk (MASK, and a BLEND variant with
// soft-edged leaves), picket and chain-link
// fences (MASK), glass panes for house windows and car windshields and side
// windows (BLEND). Each is a small .gltf + .bin (+ .png) written into a folder.
#include <filesystem>

namespace skyglass::scenegen {

/// Writes tree.gltf, tree_blend.gltf, fence_picket.gltf, fence_chainlink.gltf, window.gltf,
/// windshield.gltf and side_window.gltf (with their .bin/.png) into `dir`.
void write_procedural_assets(const std::filesystem::path& dir);

}  // namespace skyglass::scenegen
