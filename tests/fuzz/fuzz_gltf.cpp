// libFuzzer target: the glTF/GLB loader (tinygltf parsing, then every
// conversion step of load_gltf) on arbitrary bytes. The contract under test:
// any input either loads or throws SceneError. Any other exception, a
// sanitizer report, a leak, a hang or an out-of-memory is a bug.
#include "engine/scene/scene.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  // Name it as a user would: .glb for GLB magic, .gltf otherwise.
  const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
  // External buffers and images resolve against a folder that does not
  // exist, so no input can make the fuzzer read files from disk.
  try {
    (void)skyglass::scene::load_gltf_from_memory(bytes, glb ? "fuzz.glb" : "fuzz.gltf", "/nonexistent-skyglass-fuzz");
  } catch (const skyglass::scene::SceneError&) {
  }
  return 0;
}
