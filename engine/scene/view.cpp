#include "engine/scene/view.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace skyglass::scene {
namespace {

constexpr float k_pi = 3.14159265358979f;
constexpr float k_default_yfov = 0.8f;

bool finite_positive(float v) { return std::isfinite(v) && v > 0.0f; }

// Removes scale and shear from a camera-to-world matrix (Gram-Schmidt on the
// -Z and +Y axes), so the view matrix is rigid and depth stays in metres.
glm::mat4 rigid(const glm::mat4& world) {
  const glm::vec3 position{world[3]};
  glm::vec3 back{world[2]};
  glm::vec3 up{world[1]};
  if (!(glm::length(back) > 1e-12f)) back = {0, 0, 1};
  back = glm::normalize(back);
  up -= back * glm::dot(up, back);
  if (!(glm::length(up) > 1e-12f)) {
    // Degenerate up: pick any axis not parallel to `back`.
    up = std::abs(back.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    up -= back * glm::dot(up, back);
  }
  up = glm::normalize(up);
  const glm::vec3 right = glm::cross(up, back);
  glm::mat4 out{1.0f};
  out[0] = glm::vec4(right, 0);
  out[1] = glm::vec4(up, 0);
  out[2] = glm::vec4(back, 0);
  out[3] = glm::vec4(position, 1);
  return out;
}

}  // namespace

glm::mat4 vulkan_perspective(float yfov, float aspect, float znear, float zfar) {
  const float f = 1.0f / std::tan(yfov * 0.5f);
  glm::mat4 p{0.0f};
  p[0][0] = f / aspect;
  p[1][1] = -f;  // Vulkan NDC y points down.
  p[2][3] = -1.0f;  // w_clip = -z_view (distance in front of the camera)
  if (zfar <= 0.0f || std::isinf(zfar)) {
    // depth = 1 - znear / distance
    p[2][2] = -1.0f;
    p[3][2] = -znear;
  } else {
    // depth = zfar (distance - znear) / (distance (zfar - znear))
    p[2][2] = zfar / (znear - zfar);
    p[3][2] = -(zfar * znear) / (zfar - znear);
  }
  return p;
}

glm::mat4 vulkan_orthographic(float xmag, float ymag, float znear, float zfar) {
  glm::mat4 p{1.0f};
  p[0][0] = 1.0f / xmag;
  p[1][1] = -1.0f / ymag;
  p[2][2] = -1.0f / (zfar - znear);
  p[3][2] = -znear / (zfar - znear);
  return p;
}

ViewSetup camera_view(const Camera& cam, float aspect) {
  if (!finite_positive(aspect)) aspect = finite_positive(cam.aspect) ? cam.aspect : 16.0f / 9.0f;
  const glm::mat4 world = rigid(cam.world);

  ViewSetup v;
  v.position = glm::vec3(world[3]);
  v.view = glm::inverse(world);
  v.orthographic = cam.orthographic;
  v.znear = finite_positive(cam.znear) ? cam.znear : 0.1f;
  v.zfar = std::isfinite(cam.zfar) && cam.zfar > v.znear ? cam.zfar : 0.0f;
  v.yfov = finite_positive(cam.yfov) && cam.yfov < k_pi ? cam.yfov : k_default_yfov;

  if (cam.orthographic) {
    // An orthographic volume needs a finite far plane; glTF requires one, so
    // this only guards against broken input.
    if (v.zfar == 0.0f) v.zfar = v.znear + 1000.0f;
    const float ymag = std::abs(cam.ymag) > 0.0f && std::isfinite(cam.ymag) ? std::abs(cam.ymag) : 1.0f;
    v.projection = vulkan_orthographic(ymag * aspect, ymag, v.znear, v.zfar);
  } else {
    v.projection = vulkan_perspective(v.yfov, aspect, v.znear, v.zfar);
  }
  return v;
}

Camera frame_bounds(const Aabb& bounds, float yfov, float aspect) {
  if (!(finite_positive(yfov) && yfov < k_pi)) yfov = k_default_yfov;
  if (!finite_positive(aspect)) aspect = 16.0f / 9.0f;

  const glm::vec3 center = bounds.empty() ? glm::vec3(0.0f) : bounds.center();
  const float radius = std::max(bounds.empty() ? 1.0f : bounds.radius(), 1e-6f);

  // The sphere fits a cone of half angle a when distance = radius / sin(a); use
  // the narrower of the vertical and horizontal half angles, plus 5 % margin.
  const float half_v = yfov * 0.5f;
  const float half_h = std::atan(std::tan(half_v) * aspect);
  const float distance = 1.05f * radius / std::sin(std::min(half_v, half_h));

  // Raised three-quarter view: azimuth 45 degrees, elevation about 25 degrees.
  const glm::vec3 direction = glm::normalize(glm::vec3(1.0f, 0.66f, 1.0f));
  const glm::vec3 eye = center + direction * distance;

  Camera cam;
  cam.name = "frame_bounds";
  cam.yfov = yfov;
  cam.aspect = aspect;
  // distance > 1.05 radius always, so the near plane stays in front of the
  // sphere with room to spare; the far plane just behind it.
  cam.znear = std::max(0.5f * (distance - radius), 1e-4f * distance);
  cam.zfar = distance + 1.5f * radius;
  cam.world = glm::inverse(glm::lookAt(eye, center, glm::vec3(0, 1, 0)));
  return cam;
}

}  // namespace skyglass::scene
