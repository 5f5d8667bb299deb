#pragma once
// The GLFW side of a sample's window: library init, one resizable window with
// no client API (Vulkan presents into it), and the instance extensions its
// surface needs. Created before the Vulkan context, which must enable those.
#include <vulkan/vulkan_core.h>

#include <cstdint>
#include <string>
#include <vector>

struct GLFWwindow;

namespace skyglass::viewer {

class GlfwWindow {
 public:
  /// Throws std::runtime_error with GLFW's reason when there is no display or
  /// no Vulkan support, and says how to run without a window.
  GlfwWindow(uint32_t width, uint32_t height, const std::string& title);
  ~GlfwWindow();
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  GLFWwindow* handle() const { return window_; }
  /// VK_KHR_surface and the platform's surface extension.
  std::vector<std::string> instance_extensions() const;
  /// A surface on `instance`; the caller destroys it before the instance.
  VkSurfaceKHR create_surface(VkInstance instance) const;
  /// The framebuffer size in pixels (0 x 0 while minimized).
  VkExtent2D framebuffer_size() const;
  void set_title(const std::string& title);
  /// Asks for a new client size (the window system may adjust it).
  void resize(uint32_t width, uint32_t height);
  bool should_close() const;
  /// Runs the input callbacks of events that arrived since the last call.
  void poll_events();
  /// Sleeps until an event arrives or `seconds` pass (while minimized).
  void wait_events(double seconds);
  /// Seconds since GLFW started.
  double time() const;

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace skyglass::viewer
