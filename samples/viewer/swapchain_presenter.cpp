#include "samples/viewer/swapchain_presenter.hpp"

#include "engine/core/context.hpp"
#include "engine/core/errors.hpp"
#include "samples/viewer/glfw_window.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace skyglass::viewer {
namespace {

// The swapchain image receives bytes by a copy, which never converts: an
// *_SRGB or *_UNORM image both end up holding the renderer's sRGB-encoded
// bytes, which the presentation engine reads as sRGB (SRGB_NONLINEAR).
struct Choice {
  VkSurfaceFormatKHR format;
  bool bgra;
};

Choice choose_format(const std::vector<VkSurfaceFormatKHR>& formats) {
  const VkFormat preferred[] = {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_B8G8R8A8_SRGB,
                                VK_FORMAT_R8G8B8A8_SRGB};
  for (VkFormat want : preferred)
    for (const VkSurfaceFormatKHR& f : formats)
      if (f.format == want && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR)
        return {f, want == VK_FORMAT_B8G8R8A8_UNORM || want == VK_FORMAT_B8G8R8A8_SRGB};
  throw std::runtime_error("the window's surface offers no 8-bit RGBA or BGRA format in the sRGB colour space");
}

VkImageMemoryBarrier2 image_barrier(VkImage image, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                                    VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access,
                                    VkImageLayout old_layout, VkImageLayout new_layout) {
  VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  b.srcStageMask = src_stage;
  b.srcAccessMask = src_access;
  b.dstStageMask = dst_stage;
  b.dstAccessMask = dst_access;
  b.oldLayout = old_layout;
  b.newLayout = new_layout;
  b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  return b;
}

void barrier(VkCommandBuffer cmd, const VkImageMemoryBarrier2& image, const VkBufferMemoryBarrier2* buffer = nullptr) {
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.imageMemoryBarrierCount = 1;
  dep.pImageMemoryBarriers = &image;
  dep.bufferMemoryBarrierCount = buffer ? 1 : 0;
  dep.pBufferMemoryBarriers = buffer;
  vkCmdPipelineBarrier2(cmd, &dep);
}

// RGBA <-> BGRA is its own inverse: the same swap packs and unpacks.
void copy_pixels(const uint8_t* from, uint8_t* to, size_t pixels, bool swap_red_blue) {
  if (!swap_red_blue) {
    std::memcpy(to, from, pixels * 4);
    return;
  }
  for (size_t i = 0; i < pixels; ++i) {
    to[4 * i + 0] = from[4 * i + 2];
    to[4 * i + 1] = from[4 * i + 1];
    to[4 * i + 2] = from[4 * i + 0];
    to[4 * i + 3] = from[4 * i + 3];
  }
}

}  // namespace

SwapchainPresenter::SwapchainPresenter(core::Context& ctx, const GlfwWindow& window, bool capture)
    : ctx_(ctx), window_(window), capture_(capture) {
  try {
    surface_ = window.create_surface(ctx.instance());
    VkBool32 supported = VK_FALSE;
    core::vk_check(
        vkGetPhysicalDeviceSurfaceSupportKHR(ctx.physical_device(), ctx.queue_family(), surface_, &supported),
        "vkGetPhysicalDeviceSurfaceSupportKHR");
    if (!supported)
      throw std::runtime_error("the queue of device '" + ctx.info().name +
                               "' cannot present to this window; pick another device with SKYGLASS_DEVICE");
    VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;  // one buffer, re-recorded each frame
    pool.queueFamilyIndex = ctx.queue_family();
    core::vk_check(vkCreateCommandPool(ctx.device(), &pool, nullptr, &pool_), "vkCreateCommandPool");
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = pool_;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    core::vk_check(vkAllocateCommandBuffers(ctx.device(), &alloc, &cmd_), "vkAllocateCommandBuffers");
    VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    core::vk_check(vkCreateFence(ctx.device(), &fence, nullptr, &fence_), "vkCreateFence");
    VkSemaphoreCreateInfo semaphore{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    core::vk_check(vkCreateSemaphore(ctx.device(), &semaphore, nullptr, &acquired_), "vkCreateSemaphore");
    ensure_current();
  } catch (...) {
    release();  // no destructor runs for a constructor that throws
    throw;
  }
}

SwapchainPresenter::~SwapchainPresenter() {
  release();
}

void SwapchainPresenter::release() noexcept {
  VkDevice device = ctx_.device();
  vkQueueWaitIdle(ctx_.queue());  // the last copy and present may still be queued
  destroy_swapchain();
  if (acquired_) vkDestroySemaphore(device, acquired_, nullptr);
  if (fence_) vkDestroyFence(device, fence_, nullptr);
  if (pool_) vkDestroyCommandPool(device, pool_, nullptr);
  if (surface_) vkDestroySurfaceKHR(ctx_.instance(), surface_, nullptr);
  acquired_ = VK_NULL_HANDLE;
  fence_ = VK_NULL_HANDLE;
  pool_ = VK_NULL_HANDLE;
  surface_ = VK_NULL_HANDLE;
}

void SwapchainPresenter::destroy_swapchain(VkSwapchainKHR keep_old) {
  for (VkSemaphore s : rendered_) vkDestroySemaphore(ctx_.device(), s, nullptr);
  rendered_.clear();
  images_.clear();
  if (swapchain_ && swapchain_ != keep_old) vkDestroySwapchainKHR(ctx_.device(), swapchain_, nullptr);
  swapchain_ = VK_NULL_HANDLE;
}

bool SwapchainPresenter::ensure_current() {
  const VkExtent2D fb = window_.framebuffer_size();
  if (fb.width == 0 || fb.height == 0) return false;
  if (swapchain_ && fb.width == created_for_.width && fb.height == created_for_.height && !stale_) return true;
  // Nothing of the old swapchain may be in use: its semaphores go with it.
  core::vk_check(vkQueueWaitIdle(ctx_.queue()), "vkQueueWaitIdle");
  create_swapchain();
  created_for_ = fb;
  stale_ = false;
  return extent_.width > 0 && extent_.height > 0;
}

void SwapchainPresenter::create_swapchain() {
  VkPhysicalDevice gpu = ctx_.physical_device();
  VkSurfaceCapabilitiesKHR caps{};
  core::vk_check(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(gpu, surface_, &caps),
                 "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
  // Frames arrive by copy (and leave by copy when captured): no attachment use.
  const VkImageUsageFlags usage =
      VK_IMAGE_USAGE_TRANSFER_DST_BIT |
      (capture_ ? VkImageUsageFlags(VK_IMAGE_USAGE_TRANSFER_SRC_BIT) : VkImageUsageFlags(0));
  if ((caps.supportedUsageFlags & usage) != usage)
    throw std::runtime_error(std::string("the window's swapchain images cannot be a copy ") +
                             (capture_ ? "source and destination" : "destination") + " on this driver");
  uint32_t count = 0;
  vkGetPhysicalDeviceSurfaceFormatsKHR(gpu, surface_, &count, nullptr);
  std::vector<VkSurfaceFormatKHR> formats(count);
  vkGetPhysicalDeviceSurfaceFormatsKHR(gpu, surface_, &count, formats.data());
  const Choice choice = choose_format(formats);

  VkExtent2D extent = caps.currentExtent;
  if (extent.width == UINT32_MAX) {  // the surface takes the swapchain's size
    const VkExtent2D fb = window_.framebuffer_size();
    extent.width = std::clamp(fb.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height = std::clamp(fb.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  const VkSwapchainKHR old = swapchain_;
  destroy_swapchain(old);  // semaphores and image list only; `old` goes after the new one exists
  extent_ = extent;
  if (extent.width == 0 || extent.height == 0) {
    if (old) vkDestroySwapchainKHR(ctx_.device(), old, nullptr);
    return;
  }
  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = surface_;
  info.minImageCount = caps.minImageCount + 1;  // one to show, one to fill
  if (caps.maxImageCount > 0) info.minImageCount = std::min(info.minImageCount, caps.maxImageCount);
  info.imageFormat = choice.format.format;
  info.imageColorSpace = choice.format.colorSpace;
  info.imageExtent = extent;
  info.imageArrayLayers = 1;
  info.imageUsage = usage;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;  // one queue does copy and present
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                            ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                            : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
  info.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always supported; frame times are the renderer's, not vsync's
  info.clipped = VK_TRUE;
  info.oldSwapchain = old;
  const VkResult r = vkCreateSwapchainKHR(ctx_.device(), &info, nullptr, &swapchain_);
  if (old) vkDestroySwapchainKHR(ctx_.device(), old, nullptr);
  core::vk_check(r, "vkCreateSwapchainKHR");
  format_ = choice.format.format;
  bgra_ = choice.bgra;

  vkGetSwapchainImagesKHR(ctx_.device(), swapchain_, &count, nullptr);
  images_.resize(count);
  vkGetSwapchainImagesKHR(ctx_.device(), swapchain_, &count, images_.data());
  VkSemaphoreCreateInfo semaphore{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  rendered_.resize(count, VK_NULL_HANDLE);
  for (VkSemaphore& s : rendered_)
    core::vk_check(vkCreateSemaphore(ctx_.device(), &semaphore, nullptr, &s), "vkCreateSemaphore");

  const VkDeviceSize bytes = VkDeviceSize(extent.width) * extent.height * 4;
  if (staging_.size() != bytes) {
    staging_ =
        core::Buffer(ctx_, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, core::MemoryUsage::Upload, "present.staging");
    if (capture_)
      readback_ =
          core::Buffer(ctx_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, core::MemoryUsage::Readback, "present.capture");
  }
}

void SwapchainPresenter::record_copy(VkCommandBuffer cmd, VkImage image) const {
  // The acquire semaphore is waited at COPY: the layout change waits for it too.
  barrier(cmd, image_barrier(image, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT,
                             VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                             VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL));
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {extent_.width, extent_.height, 1};
  vkCmdCopyBufferToImage(cmd, staging_.handle(), image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  VkImageLayout layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  VkAccessFlags2 last_access = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  if (capture_) {
    barrier(cmd, image_barrier(image, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                               VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT, layout,
                               VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL));
    vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.handle(), 1, &region);
    layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    last_access = VK_ACCESS_2_NONE;  // a read: the execution dependency orders the transition after it
  }
  // To the presentation engine; the semaphore signal (ALL_COMMANDS) follows
  // this barrier, so no later stage needs to wait for it here. The capture
  // buffer becomes visible to the host that reads it after the fence.
  VkBufferMemoryBarrier2 to_host{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
  to_host.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  to_host.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  to_host.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
  to_host.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
  to_host.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  to_host.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  to_host.buffer = readback_.handle();
  to_host.size = VK_WHOLE_SIZE;
  barrier(cmd,
          image_barrier(image, VK_PIPELINE_STAGE_2_COPY_BIT, last_access, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
                        layout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR),
          capture_ ? &to_host : nullptr);
}

bool SwapchainPresenter::present(std::span<const uint8_t> rgba8, std::vector<uint8_t>* captured) {
  const size_t pixels = size_t(extent_.width) * extent_.height;
  if (!swapchain_ || rgba8.size() != pixels * 4)
    throw std::logic_error("SwapchainPresenter::present: the frame is not the swapchain's " +
                           std::to_string(extent_.width) + "x" + std::to_string(extent_.height));
  // The previous frame's fence was waited for: the staging buffer is free.
  copy_pixels(rgba8.data(), static_cast<uint8_t*>(staging_.mapped()), pixels, bgra_);

  uint32_t index = 0;
  VkResult r = vkAcquireNextImageKHR(ctx_.device(), swapchain_, UINT64_MAX, acquired_, VK_NULL_HANDLE, &index);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) {
    stale_ = true;
    ensure_current();
    return false;
  }
  if (r == VK_SUBOPTIMAL_KHR)
    stale_ = true;  // still presentable: show it, recreate after
  else
    core::vk_check(r, "vkAcquireNextImageKHR");

  core::vk_check(vkResetCommandBuffer(cmd_, 0), "vkResetCommandBuffer");
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  core::vk_check(vkBeginCommandBuffer(cmd_, &begin), "vkBeginCommandBuffer");
  record_copy(cmd_, images_[index]);
  core::vk_check(vkEndCommandBuffer(cmd_), "vkEndCommandBuffer");

  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = acquired_;
  wait.stageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signal.semaphore = rendered_[index];
  signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cmd_info.commandBuffer = cmd_;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.waitSemaphoreInfoCount = 1;
  submit.pWaitSemaphoreInfos = &wait;
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cmd_info;
  submit.signalSemaphoreInfoCount = 1;
  submit.pSignalSemaphoreInfos = &signal;
  core::vk_check(vkQueueSubmit2(ctx_.queue(), 1, &submit, fence_), "vkQueueSubmit2 (present copy)");

  VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  info.waitSemaphoreCount = 1;
  info.pWaitSemaphores = &rendered_[index];
  info.swapchainCount = 1;
  info.pSwapchains = &swapchain_;
  info.pImageIndices = &index;
  r = vkQueuePresentKHR(ctx_.queue(), &info);
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR)
    stale_ = true;
  else
    core::vk_check(r, "vkQueuePresentKHR");

  core::vk_check(vkWaitForFences(ctx_.device(), 1, &fence_, VK_TRUE, UINT64_MAX), "vkWaitForFences");
  core::vk_check(vkResetFences(ctx_.device(), 1, &fence_), "vkResetFences");
  if (captured) {
    if (!capture_) throw std::logic_error("SwapchainPresenter::present: capture was not enabled");
    captured->resize(pixels * 4);
    copy_pixels(static_cast<const uint8_t*>(readback_.mapped()), captured->data(), pixels, bgra_);
  }
  ctx_.validation().throw_if_fatal();
  return true;
}

}  // namespace skyglass::viewer
