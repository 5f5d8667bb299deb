#include "samples/viewer/glfw_window.hpp"

#include "engine/core/errors.hpp"

#define GLFW_INCLUDE_NONE
#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <stdexcept>

namespace skyglass::viewer {
namespace {

std::string glfw_error() {
  const char* text = nullptr;
  glfwGetError(&text);
  return text ? text : "no reason given";
}

[[noreturn]] void no_window(const std::string& what) {
  throw std::runtime_error("cannot open a window: " + what +
                           "; without a display, run headless with --frames N --out DIR");
}

}  // namespace

GlfwWindow::GlfwWindow(uint32_t width, uint32_t height, const std::string& title) {
  if (!glfwInit()) no_window("glfwInit failed (" + glfw_error() + ")");
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    no_window("GLFW finds no Vulkan loader");
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);  // Vulkan presents; no GL context
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);     // the presenter recreates its swapchain
  window_ = glfwCreateWindow(int(width), int(height), title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string reason = glfw_error();
    glfwTerminate();
    no_window("glfwCreateWindow failed (" + reason + ")");
  }
}

GlfwWindow::~GlfwWindow() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

std::vector<std::string> GlfwWindow::instance_extensions() const {
  uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  if (!names) no_window("GLFW knows no Vulkan surface extension for this display (" + glfw_error() + ")");
  return std::vector<std::string>(names, names + count);
}

VkSurfaceKHR GlfwWindow::create_surface(VkInstance instance) const {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  core::vk_check(glfwCreateWindowSurface(instance, window_, nullptr, &surface), "glfwCreateWindowSurface");
  return surface;
}

VkExtent2D GlfwWindow::framebuffer_size() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return VkExtent2D{uint32_t(std::max(w, 0)), uint32_t(std::max(h, 0))};
}

void GlfwWindow::set_title(const std::string& title) {
  glfwSetWindowTitle(window_, title.c_str());
}

void GlfwWindow::resize(uint32_t width, uint32_t height) {
  glfwSetWindowSize(window_, int(width), int(height));
}

bool GlfwWindow::should_close() const {
  return glfwWindowShouldClose(window_) != 0;
}

void GlfwWindow::poll_events() {
  glfwPollEvents();
}

void GlfwWindow::wait_events(double seconds) {
  glfwWaitEventsTimeout(seconds);
}

double GlfwWindow::time() const {
  return glfwGetTime();
}

}  // namespace skyglass::viewer
