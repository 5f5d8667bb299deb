#pragma once
// Frustum culling of a draw list on the CPU: the draws whose world bounds
// intersect the view frustum, in their original order. lavapipe (and any
// driver) pays per draw; a street view sees about half of the village's draws.
#include "engine/scene/view.hpp"
#include "passes/draw_list.hpp"

namespace skyglass::renderer {

/// Replaces `out` with the items of `all` whose world bounds are at least
/// partly inside the frustum of `view` (conservative: a box that only touches
/// a plane is kept). Order is kept, so depth-test ties resolve as before.
void cull_to_frustum(const passes::DrawList& all, const scene::ViewSetup& view, passes::DrawList& out);

}  // namespace skyglass::renderer
