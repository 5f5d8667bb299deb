#include "atmosphere_render_support.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace skyglass::test {

renderer::FrameSettings atmosphere_settings(uint32_t w, uint32_t h, bool fp32) {
  renderer::FrameSettings s;
  s.width = w;
  s.height = h;
  s.lighting = renderer::LightingMode::Atmosphere;
  s.luts = small_lut_settings(2, fp32);
  s.exposure_mode = skyglass::ExposureMode::Ev100;
  s.exposure = 12.0f;
  return s;
}

scene::ViewSetup look(glm::vec3 eye, float pitch_deg, float yaw_deg, float fov_deg, float aspect) {
  const float p = glm::radians(pitch_deg), y = glm::radians(yaw_deg);
  const glm::vec3 forward(std::sin(y) * std::cos(p), std::sin(p), -std::cos(y) * std::cos(p));
  const glm::vec3 up = std::abs(forward.y) > 0.999f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
  scene::Camera cam;
  cam.world = glm::inverse(glm::lookAt(eye, eye + forward, up));
  cam.yfov = glm::radians(fov_deg);
  cam.znear = 0.05f;
  cam.zfar = 0.0f;
  return scene::camera_view(cam, aspect);
}

glm::dvec3 mean_radiance(const renderer::Frame& f) {
  glm::dvec3 sum(0.0);
  for (size_t i = 0; i < f.radiance.size(); i += 4)
    sum += glm::dvec3(f.radiance[i], f.radiance[i + 1], f.radiance[i + 2]);
  return sum / double(f.radiance.size() / 4);
}

glm::dvec3 pixel(const renderer::Frame& f, uint32_t x, uint32_t y) {
  const size_t i = (size_t(y) * f.width + x) * 4;
  return glm::dvec3(f.radiance[i], f.radiance[i + 1], f.radiance[i + 2]);
}

double luminance(glm::dvec3 spectral) {
  return 0.0176 * spectral.r + 0.9950 * spectral.g + 0.0386 * spectral.b;
}

}  // namespace skyglass::test
