#pragma once
// Shows the renderer's tonemapped frame in a window. The renderer hands its
// frame back in host memory (renderer::Frame::ldr), so each frame is written
// into a host-visible staging buffer and copied into the acquired swapchain
// image; with capture on, the presented image is copied back out as well, so a
// test sees exactly the pixels that went to the screen. One frame in flight:
// the renderer already waits for every frame, so more would buy nothing.
#include "engine/core/buffer.hpp"

#include <vulkan/vulkan_core.h>

#include <cstdint>
#include <span>
#include <vector>

namespace skyglass::core {
class Context;
}

namespace skyglass::viewer {

class GlfwWindow;

class SwapchainPresenter {
 public:
  /// `ctx` must have VK_KHR_swapchain and the window's instance extensions.
  /// Throws when the queue cannot present to the window or the surface cannot
  /// be a copy destination (and, with `capture`, a copy source).
  SwapchainPresenter(core::Context& ctx, const GlfwWindow& window, bool capture);
  ~SwapchainPresenter();
  SwapchainPresenter(const SwapchainPresenter&) = delete;
  SwapchainPresenter& operator=(const SwapchainPresenter&) = delete;

  /// The size to render at; 0 x 0 while the window is minimized.
  VkExtent2D extent() const { return extent_; }
  /// Recreates the swapchain when the window's size no longer matches it.
  /// Returns false while the window is minimized (nothing to present to).
  bool ensure_current();

  /// Presents an sRGB RGBA8 image of extent() pixels (rows top first). Returns
  /// false when the swapchain went out of date and the frame was dropped (it is
  /// recreated; render the next frame at the new extent()). With capture on,
  /// `captured` receives the presented pixels as RGBA8.
  bool present(std::span<const uint8_t> rgba8, std::vector<uint8_t>* captured = nullptr);

 private:
  void create_swapchain();
  void release() noexcept;
  void destroy_swapchain(VkSwapchainKHR keep_old = VK_NULL_HANDLE);
  void record_copy(VkCommandBuffer cmd, VkImage image) const;

  core::Context& ctx_;
  const GlfwWindow& window_;
  bool capture_;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  bool bgra_ = false;  ///< the swapchain stores B, G, R, A: swizzle on the host
  VkExtent2D extent_{0, 0};
  VkExtent2D created_for_{0, 0};  ///< the window size the swapchain was made for
  bool stale_ = false;            ///< out of date or suboptimal: recreate before the next frame
  std::vector<VkImage> images_;
  std::vector<VkSemaphore> rendered_;  ///< per swapchain image: copy done, the present waits on it
  VkSemaphore acquired_ = VK_NULL_HANDLE;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  core::Buffer staging_;
  core::Buffer readback_;
};

}  // namespace skyglass::viewer
