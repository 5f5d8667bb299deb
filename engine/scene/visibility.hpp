// What a camera view sees of a scene, counted on the CPU: draws whose world
// bounding box intersects the view frustum (no occlusion culling). Used by
// `skyglass stats` and the scene tests; the counts match what the G-buffer
// and transparency passes are asked to draw from that view.
#pragma once

#include "engine/scene/scene.hpp"
#include "engine/scene/scene_file.hpp"
#include "engine/scene/view.hpp"

#include <cstdint>
#include <vector>

namespace skyglass::scene {

struct ViewCounts {
  uint64_t objects = 0;    ///< scene-file objects with at least one visible draw
  uint64_t draws = 0;
  uint64_t triangles = 0;  ///< of visible draws
  uint64_t vertices = 0;   ///< of visible draws (each primitive's vertex range)
  uint64_t blend_draws = 0, blend_triangles = 0;  ///< the BLEND (transparent) part of the above
};

/// True when the box (world space) is at least partly inside the frustum of
/// view_projection (Vulkan clip space, depth 0..1; no far plane when `infinite_far`).
bool box_in_frustum(const Aabb& box, const glm::mat4& view_projection, bool infinite_far);

/// Counts over `objects` (pass every draw as one object when the scene did
/// not come from a scene file: see objects_of()).
ViewCounts count_visible(const Scene& scene, const std::vector<SceneObject>& objects, const ViewSetup& view);

/// One object per draw, for plain glTF scenes.
std::vector<SceneObject> objects_of(const Scene& scene);

/// `file` without the draws of BLEND materials; each object keeps its opaque
/// draws (an object of only BLEND draws stays, with none). What the rest of a
/// frame costs and shows with no transparency technique in it.
SceneFile without_blend_draws(SceneFile file);

}  // namespace skyglass::scene
