#include "samples/viewer/fly_camera.hpp"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace skyglass::viewer {
namespace {
// Just short of straight up or down, where the look-at basis degenerates.
constexpr double k_max_pitch = 1.55;
constexpr double k_radians_per_px = 0.004;
}  // namespace

void FlyCamera::set(const SceneView& view) {
  base_ = view;
  const Vec3& p = view.pose.position;
  const Quat& q = view.pose.orientation;
  position_ = glm::vec3(float(p[0]), float(p[1]), float(p[2]));
  // The camera looks down its local -Z.
  const glm::vec3 f =
      glm::normalize(glm::quat(float(q[0]), float(q[1]), float(q[2]), float(q[3])) * glm::vec3(0, 0, -1));
  yaw_ = std::atan2(-double(f.x), -double(f.z));
  pitch_ = std::clamp(std::asin(std::clamp(double(f.y), -1.0, 1.0)), -k_max_pitch, k_max_pitch);
}

glm::vec3 FlyCamera::forward() const {
  return glm::vec3(float(-std::sin(yaw_) * std::cos(pitch_)), float(std::sin(pitch_)),
                   float(-std::cos(yaw_) * std::cos(pitch_)));
}

SceneView FlyCamera::view() const {
  SceneView v = base_;
  const glm::vec3 target = position_ + forward();
  v.pose = CameraPose::look_at({position_.x, position_.y, position_.z}, {target.x, target.y, target.z});
  return v;
}

void FlyCamera::look(double dx_px, double dy_px) {
  yaw_ = std::remainder(yaw_ - dx_px * k_radians_per_px, 2.0 * std::numbers::pi);
  pitch_ = std::clamp(pitch_ - dy_px * k_radians_per_px, -k_max_pitch, k_max_pitch);
}

void FlyCamera::move(const glm::vec3& axes, double seconds, double speed_m_per_s) {
  const glm::vec3 f = forward();
  const glm::vec3 right = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
  const glm::vec3 step = right * axes.x + glm::vec3(0, 1, 0) * axes.y + f * axes.z;
  if (glm::length(step) > 0.0f) position_ += glm::normalize(step) * float(seconds * speed_m_per_s);
}

void SunControl::set(const Vec3& direction) {
  // Inverse of skyglass::sun_direction (north = -Z, east = +X).
  const glm::vec3 d = glm::normalize(glm::vec3(float(direction[0]), float(direction[1]), float(direction[2])));
  elevation_deg_ = std::asin(std::clamp(double(d.y), -1.0, 1.0)) * 180.0 / std::numbers::pi;
  azimuth_deg_ = std::atan2(double(d.x), -double(d.z)) * 180.0 / std::numbers::pi;
  if (azimuth_deg_ < 0.0) azimuth_deg_ += 360.0;
}

Vec3 SunControl::direction() const {
  return sun_direction(elevation_deg_, azimuth_deg_);
}

void SunControl::move(double azimuth_deg_per_s, double elevation_deg_per_s, double seconds) {
  azimuth_deg_ = std::fmod(azimuth_deg_ + azimuth_deg_per_s * seconds + 360.0, 360.0);
  elevation_deg_ = std::clamp(elevation_deg_ + elevation_deg_per_s * seconds, -20.0, 90.0);
}

}  // namespace skyglass::viewer
