// skyglass-scenegen: writes the seed paper's test scenes (village, traffic,
// teapots) and the procedural models they use into an output folder. The
// output is byte-identical on every run (fixed layouts, seeded randomness,
// sorted JSON keys); scene files refer to the repository's assets by
// relative path, so keep the output folder where it was generated.
#include "tools/scenegen/procedural_assets.hpp"
#include "tools/scenegen/scene_layouts.hpp"

#include <fstream>
#include <iostream>
#include <string>

namespace {

int usage() {
  std::cerr << "usage: skyglass-scenegen --out DIR [--assets DIR]\n"
               "  writes DIR/village.json, DIR/traffic.json, DIR/teapots.json and DIR/generated/*\n"
               "  --assets: the repository's assets/gltf folder (default: " SKYGLASS_ASSET_DIR "/gltf)\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace skyglass::scenegen;
  LayoutInputs in;
  in.assets_dir = std::filesystem::path(SKYGLASS_ASSET_DIR) / "gltf";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--out" || a == "--assets") && i + 1 < argc) {
      (a == "--out" ? in.out_dir : in.assets_dir) = argv[++i];
    } else {
      std::cerr << "skyglass-scenegen: unknown argument '" << a << "'\n";
      return usage();
    }
  }
  if (in.out_dir.empty()) return usage();
  try {
    in.out_dir = std::filesystem::absolute(in.out_dir).lexically_normal();
    in.assets_dir = std::filesystem::absolute(in.assets_dir).lexically_normal();
    in.generated_dir = in.out_dir / "generated";
    std::filesystem::create_directories(in.generated_dir);
    write_procedural_assets(in.generated_dir);
    const std::pair<const char*, nlohmann::json> scenes[] = {
        {"village", village_scene(in)}, {"traffic", traffic_scene(in)}, {"teapots", teapots_scene(in)}};
    for (const auto& [name, doc] : scenes) {
      const auto path = in.out_dir / (std::string(name) + ".json");
      std::ofstream out(path, std::ios::binary);
      out << doc.dump(1) << "\n";
      if (!out) throw std::runtime_error("cannot write " + path.string());
      std::cerr << "skyglass-scenegen: wrote " << path.string() << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "skyglass-scenegen: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
