#pragma once
// A first-person camera for the samples' windows: yaw and pitch from mouse
// drags, movement along the view axes from keys; and the sun as elevation and
// azimuth (north = world -Z, east = +X, as skyglass::sun_direction) moved by
// keys. Plain state, no window system: the window code feeds it deltas.
#include "skyglass/engine.hpp"

#include <glm/glm.hpp>

namespace skyglass::viewer {

class FlyCamera {
 public:
  /// Takes position, heading and field of view from `view` (its roll is dropped).
  void set(const SceneView& view);
  /// The view with the current pose (name and field of view as given to set()).
  SceneView view() const;

  /// Turns by a mouse movement in pixels (right and down positive).
  void look(double dx_px, double dy_px);
  /// Moves by `axes` (x right, y up, z forward; each -1..1) for `seconds`.
  void move(const glm::vec3& axes, double seconds, double speed_m_per_s);

  glm::vec3 position() const { return position_; }
  glm::vec3 forward() const;

 private:
  SceneView base_;
  glm::vec3 position_{0.0f};
  double yaw_ = 0.0;    ///< radians, 0 looks down world -Z, positive turns left (towards -X)
  double pitch_ = 0.0;  ///< radians, positive looks up
};

/// The sun as a direction the keys can move: elevation clamped to [-20, 90] deg.
class SunControl {
 public:
  void set(const Vec3& direction);
  Vec3 direction() const;
  /// Moves the sun by the given rates (deg per second) for `seconds`.
  void move(double azimuth_deg_per_s, double elevation_deg_per_s, double seconds);
  double elevation_deg() const { return elevation_deg_; }
  double azimuth_deg() const { return azimuth_deg_; }

 private:
  double elevation_deg_ = 35.0;
  double azimuth_deg_ = 200.0;  ///< clockwise from north (-Z)
};

}  // namespace skyglass::viewer
