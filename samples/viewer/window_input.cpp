#include "samples/viewer/window_input.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace skyglass::viewer {
namespace {
WindowInput& self(GLFWwindow* window) {
  return *static_cast<WindowInput*>(glfwGetWindowUserPointer(window));
}
}  // namespace

WindowInput::WindowInput(GLFWwindow* window) : window_(window) {
  glfwSetWindowUserPointer(window, this);
  glfwSetKeyCallback(window, &WindowInput::on_key);
  glfwSetCursorPosCallback(window, &WindowInput::on_cursor);
  glfwSetScrollCallback(window, &WindowInput::on_scroll);
}

WindowInput::~WindowInput() {
  glfwSetKeyCallback(window_, nullptr);
  glfwSetCursorPosCallback(window_, nullptr);
  glfwSetScrollCallback(window_, nullptr);
  glfwSetWindowUserPointer(window_, nullptr);
}

InputEvents WindowInput::take() {
  InputEvents e = events_;
  events_ = InputEvents{};
  return e;
}

HeldKeys WindowInput::held() const {
  const auto down = [&](int key) { return glfwGetKey(window_, key) == GLFW_PRESS ? 1.0f : 0.0f; };
  HeldKeys h;
  h.move = glm::vec3(down(GLFW_KEY_D) - down(GLFW_KEY_A), down(GLFW_KEY_E) - down(GLFW_KEY_Q),
                     down(GLFW_KEY_W) - down(GLFW_KEY_S));
  h.fast = down(GLFW_KEY_LEFT_SHIFT) + down(GLFW_KEY_RIGHT_SHIFT) > 0.0f;
  h.sun_azimuth = down(GLFW_KEY_RIGHT) - down(GLFW_KEY_LEFT);
  h.sun_elevation = down(GLFW_KEY_UP) - down(GLFW_KEY_DOWN);
  return h;
}

void WindowInput::on_key(GLFWwindow* window, int key, int /*scancode*/, int action, int mods) {
  if (action != GLFW_PRESS) return;
  InputEvents& e = self(window).events_;
  if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(window, GLFW_TRUE);
  if (key == GLFW_KEY_V) e.view_step += (mods & GLFW_MOD_SHIFT) ? -1 : 1;
  if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9) e.view_number = key - GLFW_KEY_1;
  if (key == GLFW_KEY_P) e.toggle_pass_times = !e.toggle_pass_times;
}

void WindowInput::on_cursor(GLFWwindow* window, double x, double y) {
  WindowInput& in = self(window);
  const glm::dvec2 now(x, y);
  if (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS && in.last_cursor_) {
    in.events_.look_dx += now.x - in.last_cursor_->x;
    in.events_.look_dy += now.y - in.last_cursor_->y;
  }
  in.last_cursor_ = now;
}

void WindowInput::on_scroll(GLFWwindow* window, double /*dx*/, double dy) {
  self(window).events_.scroll += dy;
}

}  // namespace skyglass::viewer
