#pragma once
// The seed paper's test scenes as scene files (docs/scene-file.md):
//   village  - houses with BLEND windows, parked cars with BLEND windshields,
//              streets, picket and chain-link fences, a 400-tree forest; 13 views
//   traffic  - a long road full of cars between rows of houses; 5 views, one
//              through a windshield from inside a car
//   teapots  - overlapping transparent teapots in saturated colours; 2 views
// Layouts are fixed or seeded, so the files are identical on every run.
#include <nlohmann/json.hpp>

#include <filesystem>

namespace skyglass::scenegen {

struct LayoutInputs {
  std::filesystem::path out_dir;     ///< where the scene files go
  std::filesystem::path assets_dir;  ///< the repo's assets/gltf
  std::filesystem::path generated_dir;  ///< the procedural models (write_procedural_assets)
};

nlohmann::json village_scene(const LayoutInputs& in);
nlohmann::json traffic_scene(const LayoutInputs& in);
nlohmann::json teapots_scene(const LayoutInputs& in);

}  // namespace skyglass::scenegen
