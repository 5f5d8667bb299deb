#include "engine/renderer/draw_culling.hpp"

#include "engine/scene/visibility.hpp"

namespace skyglass::renderer {

void cull_to_frustum(const passes::DrawList& all, const scene::ViewSetup& view, passes::DrawList& out) {
  out.items.clear();
  const glm::mat4 view_projection = view.projection * view.view;
  const bool infinite_far = !view.orthographic && view.zfar == 0.0f;
  for (const passes::DrawItem& item : all.items)
    if (scene::box_in_frustum(item.world_bounds, view_projection, infinite_far)) out.items.push_back(item);
}

}  // namespace skyglass::renderer
