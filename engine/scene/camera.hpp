// A camera as glTF describes it: intrinsics plus a camera-to-world transform.
// view.hpp turns it into the matrices the renderer uses.
#pragma once

#include <glm/glm.hpp>

#include <string>

namespace skyglass::scene {

/// glTF convention: the camera looks down its local -Z with +Y up.
/// Units are metres (glTF's), angles radians.
struct Camera {
  std::string name;
  bool orthographic = false;
  /// Perspective: full vertical field of view.
  float yfov = 0.8f;
  /// Width / height from the file; 0 = unspecified (use the output's).
  float aspect = 0.0f;
  float znear = 0.1f;
  /// 0 = infinite far plane (perspective only; orthographic needs a finite one).
  float zfar = 0.0f;
  /// Orthographic: half width and half height of the view volume.
  float xmag = 1.0f, ymag = 1.0f;
  /// Camera-to-world. May carry scale from the node hierarchy; camera_view()
  /// removes it, so view space is always rigid (distances in metres).
  glm::mat4 world{1.0f};
};

}  // namespace skyglass::scene
