#pragma once
// What a pass's execute() sees: the command buffer and the physical resources it
// declared in setup(). Asking for anything else throws, so a pass cannot touch a
// resource the compiler did not synchronize.
#include "rendergraph/graph.hpp"

#include <vulkan/vulkan_core.h>

#include <vector>

namespace skyglass::core {
class Context;
class Image;
class Buffer;
}  // namespace skyglass::core

namespace skyglass::rg {

class ResourcePool;

class PassContext {
 public:
  PassContext(core::Context& ctx, VkCommandBuffer cmd, const RenderGraph& graph, const PassNode& pass,
              const ResourcePool& pool)
      : ctx_(ctx), cmd_(cmd), graph_(graph), pass_(pass), pool_(pool) {}

  core::Context& context() const { return ctx_; }
  VkCommandBuffer cmd() const { return cmd_; }
  const PassNode& pass() const { return pass_; }

  /// The physical image behind `h`; throws std::logic_error if this pass did not declare it.
  const core::Image& image(ImageHandle h) const;
  const core::Buffer& buffer(BufferHandle h) const;
  /// Layout the compiler put `h` in for this pass (for descriptors).
  VkImageLayout layout(ImageHandle h) const;

 private:
  const AccessRecord& declared(ResourceKind kind, uint32_t index) const;
  core::Context& ctx_;
  VkCommandBuffer cmd_;
  const RenderGraph& graph_;
  const PassNode& pass_;
  const ResourcePool& pool_;
};

}  // namespace skyglass::rg
