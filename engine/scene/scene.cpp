#include "engine/scene/scene.hpp"

namespace skyglass::scene {

bool Scene::has_blend_materials() const {
  for (const Draw& d : draws) {
    if (d.primitive >= primitives.size()) continue;
    const uint32_t m = primitives[d.primitive].material;
    if (m < materials.size() && materials[m].alpha_mode == AlphaMode::Blend) return true;
  }
  return false;
}

}  // namespace skyglass::scene
