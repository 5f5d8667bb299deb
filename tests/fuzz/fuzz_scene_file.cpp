// libFuzzer target: the scene-file parser and composer on arbitrary text.
// Models resolve against assets/scenes/, as in the example scene, so seeds
// that name ../gltf/Box/glTF-Binary/Box.glb exercise composition (prefabs,
// material overrides, instance sets) as well as parsing. The contract under
// test: any input either loads or throws SceneError.
#include "engine/scene/scene_file_desc.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto desc = skyglass::scene::file::parse(text, "fuzz.json");
    (void)skyglass::scene::file::compose(desc, SKYGLASS_FUZZ_SCENE_DIR);
  } catch (const skyglass::scene::SceneError&) {
  }
  return 0;
}
