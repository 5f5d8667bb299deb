#include "engine/scene/visibility.hpp"

#include <algorithm>

namespace skyglass::scene {

bool box_in_frustum(const Aabb& box, const glm::mat4& vp, bool infinite_far) {
  if (box.empty()) return false;
  // Gribb-Hartmann planes from the rows of the matrix; Vulkan clip space has
  // -w <= x, y <= w and 0 <= z <= w.
  const glm::vec4 r0(vp[0][0], vp[1][0], vp[2][0], vp[3][0]);
  const glm::vec4 r1(vp[0][1], vp[1][1], vp[2][1], vp[3][1]);
  const glm::vec4 r2(vp[0][2], vp[1][2], vp[2][2], vp[3][2]);
  const glm::vec4 r3(vp[0][3], vp[1][3], vp[2][3], vp[3][3]);
  const glm::vec4 planes[6] = {r3 + r0, r3 - r0, r3 + r1, r3 - r1, r2, r3 - r2};
  const int count = infinite_far ? 5 : 6;
  for (int i = 0; i < count; ++i) {
    const glm::vec4& p = planes[i];
    // The box corner farthest along the plane normal.
    const glm::vec3 corner(p.x >= 0 ? box.max.x : box.min.x, p.y >= 0 ? box.max.y : box.min.y,
                           p.z >= 0 ? box.max.z : box.min.z);
    if (glm::dot(glm::vec3(p), corner) + p.w < 0.0f) return false;
  }
  return true;
}

ViewCounts count_visible(const Scene& scene, const std::vector<SceneObject>& objects, const ViewSetup& view) {
  ViewCounts c;
  const glm::mat4 vp = view.projection * view.view;
  const bool infinite = view.orthographic ? false : view.zfar == 0.0f;
  for (const SceneObject& o : objects) {
    bool any = false;
    for (uint32_t i = o.first_draw; i < o.first_draw + o.draw_count && i < scene.draws.size(); ++i) {
      const Draw& d = scene.draws[i];
      const Primitive& p = scene.primitives[d.primitive];
      if (!box_in_frustum(p.bounds.transformed(d.world), vp, infinite)) continue;
      any = true;
      ++c.draws;
      c.triangles += p.index_count / 3;
      c.vertices += p.vertex_count;
      if (scene.is_blend(d)) {
        ++c.blend_draws;
        c.blend_triangles += p.index_count / 3;
      }
    }
    c.objects += any;
  }
  return c;
}

std::vector<SceneObject> objects_of(const Scene& scene) {
  std::vector<SceneObject> out;
  out.reserve(scene.draws.size());
  for (uint32_t i = 0; i < scene.draws.size(); ++i) out.push_back(SceneObject{"draw " + std::to_string(i), i, 1});
  return out;
}

SceneFile without_blend_draws(SceneFile file) {
  std::vector<Draw> kept;
  kept.reserve(file.scene.draws.size());
  // new_index[i]: draws of the original 0..i-1 that were kept, so an object's
  // range [first, first + count) maps to [new_index[first], new_index[first + count]).
  std::vector<uint32_t> new_index(file.scene.draws.size() + 1, 0);
  for (size_t i = 0; i < file.scene.draws.size(); ++i) {
    new_index[i] = uint32_t(kept.size());
    if (!file.scene.is_blend(file.scene.draws[i])) kept.push_back(file.scene.draws[i]);
  }
  new_index[file.scene.draws.size()] = uint32_t(kept.size());
  for (SceneObject& o : file.objects) {
    const size_t first = std::min<size_t>(o.first_draw, file.scene.draws.size());
    const size_t end = std::min<size_t>(size_t(o.first_draw) + o.draw_count, file.scene.draws.size());
    o.first_draw = new_index[first];
    o.draw_count = new_index[end] - new_index[first];
  }
  file.scene.draws = std::move(kept);
  return file;
}

}  // namespace skyglass::scene
