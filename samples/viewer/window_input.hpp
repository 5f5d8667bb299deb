#pragma once
// Keyboard and mouse of a sample's window, turned into what the viewer acts
// on: discrete commands (next view, pass times on/off, quit) collected by GLFW
// callbacks between frames, and held keys and mouse drags read once a frame.
#include <glm/glm.hpp>

#include <optional>

struct GLFWwindow;

namespace skyglass::viewer {

/// What happened since the previous take().
struct InputEvents {
  int view_step = 0;                ///< V: +1, Shift+V: -1 (summed)
  std::optional<int> view_number;   ///< 1-9: that view (0-based here)
  bool toggle_pass_times = false;   ///< P
  double look_dx = 0, look_dy = 0;  ///< mouse movement with the left button held, pixels
  double scroll = 0;                ///< wheel steps (camera speed)
};

/// What is held down now.
struct HeldKeys {
  glm::vec3 move{0.0f};                       ///< x right (D/A), y up (E/Q), z forward (W/S)
  bool fast = false;                          ///< Shift
  double sun_azimuth = 0, sun_elevation = 0;  ///< arrows: -1, 0 or 1
};

class WindowInput {
 public:
  /// Installs the callbacks; `window` must outlive this object.
  explicit WindowInput(GLFWwindow* window);
  ~WindowInput();
  WindowInput(const WindowInput&) = delete;
  WindowInput& operator=(const WindowInput&) = delete;

  /// The events since the last call, then cleared.
  InputEvents take();
  HeldKeys held() const;

 private:
  static void on_key(GLFWwindow* window, int key, int scancode, int action, int mods);
  static void on_cursor(GLFWwindow* window, double x, double y);
  static void on_scroll(GLFWwindow* window, double dx, double dy);

  GLFWwindow* window_;
  InputEvents events_;
  std::optional<glm::dvec2> last_cursor_;
};

}  // namespace skyglass::viewer
