#pragma once
// Helpers of the atmospheric lighting tests (full and fast sky paths): small
// tables, frame settings, a camera by pitch and yaw, and pixel statistics.
#include "engine/renderer/renderer.hpp"
#include "engine/scene/view.hpp"
#include "tests/support/small_lut_settings.hpp"

#include <glm/glm.hpp>

namespace skyglass::test {

/// Frame settings with small tables (tests/support/small_lut_settings.hpp, 2 orders):
/// these tests check robustness, trends and the fast path against the full one, not
/// table accuracy (tests/atmosphere checks that).
renderer::FrameSettings atmosphere_settings(uint32_t w, uint32_t h, bool fp32 = false);
/// A camera at `eye`; yaw 0 looks north (-Z), positive yaw turns east (+X), as sun azimuths do.
scene::ViewSetup look(glm::vec3 eye, float pitch_deg, float yaw_deg = 0.0f, float fov_deg = 60.0f,
                      float aspect = 16.0f / 9.0f);
glm::dvec3 mean_radiance(const renderer::Frame& f);
glm::dvec3 pixel(const renderer::Frame& f, uint32_t x, uint32_t y);
/// Relative weights of 680/550/440 nm under the photopic curve; only ratios are compared.
double luminance(glm::dvec3 spectral);

}  // namespace skyglass::test
