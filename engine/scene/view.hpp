// View and projection matrices for Vulkan, and automatic framing of a scene.
//
// Conventions (everything the renderer's shaders rely on):
//  * World and view space are right-handed. View space looks down -Z, +Y up,
//    +X right (the glTF camera convention); the view matrix is rigid, so a
//    view-space length is a world-space length in metres.
//  * The projection maps straight to Vulkan clip space: NDC x right, y DOWN
//    (the projection negates y, so no negative viewport height is needed),
//    depth in [0, 1] with 0 at znear and 1 at zfar (standard, not reversed Z).
//    With zfar == 0 the far plane is at infinity: depth -> 1 as distance -> inf.
//  * Front faces stay counter-clockwise in world space; because y is flipped,
//    they appear clockwise in framebuffer coordinates. Set
//    VkPipelineRasterizationStateCreateInfo::frontFace = VK_FRONT_FACE_CLOCKWISE
//    (and swap it again for Draw::flips_winding).
#pragma once

#include "engine/scene/aabb.hpp"
#include "engine/scene/camera.hpp"

#include <glm/glm.hpp>

namespace skyglass::scene {

/// Everything a frame needs from a camera.
struct ViewSetup {
  glm::mat4 view{1.0f};        ///< world -> view (rigid)
  glm::mat4 projection{1.0f};  ///< view -> Vulkan clip space (see the file comment)
  glm::vec3 position{0.0f};    ///< camera position in world space
  float znear = 0.1f;
  float zfar = 0.0f;  ///< 0 = infinite
  float yfov = 0.8f;  ///< perspective only
  bool orthographic = false;
};

/// Perspective projection to Vulkan clip space (y down, depth 0 at znear, 1 at
/// zfar). zfar == 0 (or infinity) gives an infinite far plane.
glm::mat4 vulkan_perspective(float yfov, float aspect, float znear, float zfar);

/// Orthographic projection to Vulkan clip space. xmag/ymag are half extents
/// (glTF's meaning); depth 0 at znear, 1 at zfar (must be finite, > znear).
glm::mat4 vulkan_orthographic(float xmag, float ymag, float znear, float zfar);

/// The view of `cam` for an output of the given aspect (width / height), which
/// overrides the file's aspect so the image is never stretched: perspective
/// keeps yfov; orthographic keeps ymag and widens xmag = ymag * aspect.
/// Bad values (yfov outside (0, pi), znear <= 0, orthographic zfar <= znear,
/// aspect <= 0) are replaced by safe ones instead of producing NaNs.
ViewSetup camera_view(const Camera& cam, float aspect);

/// A perspective camera that sees all of `bounds`: it looks at the box centre
/// from a raised three-quarter angle (from the +X +Y +Z side), far enough that
/// the bounding sphere fits both the vertical field of view and the horizontal
/// one at `aspect`, with znear/zfar hugging the sphere. An empty box frames the
/// unit sphere at the origin.
Camera frame_bounds(const Aabb& bounds, float yfov = 0.8f, float aspect = 16.0f / 9.0f);

}  // namespace skyglass::scene
