#include "engine/scene/scene.hpp"

#include <algorithm>
#include <cmath>

namespace skyglass::scene {

void TextureRef::transform_rows(glm::vec3& row0, glm::vec3& row1) const {
  // KHR_texture_transform: M = T * R * S with R = [cos sin; -sin cos].
  const float c = std::cos(rotation), s = std::sin(rotation);
  row0 = glm::vec3(c * scale.x, s * scale.y, offset.x);
  row1 = glm::vec3(-s * scale.x, c * scale.y, offset.y);
}

bool Scene::is_blend(const Draw& d) const {
  if (d.primitive >= primitives.size()) return false;
  const uint32_t m = primitives[d.primitive].material;
  return m < materials.size() && materials[m].alpha_mode == AlphaMode::Blend;
}

bool Scene::has_blend_materials() const {
  return std::any_of(draws.begin(), draws.end(), [&](const Draw& d) { return is_blend(d); });
}

}  // namespace skyglass::scene
