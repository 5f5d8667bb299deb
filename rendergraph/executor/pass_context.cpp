#include "rendergraph/executor/pass_context.hpp"

#include "engine/core/image.hpp"
#include "rendergraph/executor/resource_pool.hpp"

#include <stdexcept>

namespace skyglass::rg {

const AccessRecord& PassContext::declared(ResourceKind kind, uint32_t index) const {
  for (const AccessRecord& a : pass_.accesses)
    if (a.kind == kind && a.resource == index) return a;
  const std::string what = index < graph_.resources().size() ? graph_.resources()[index].name : "#" + std::to_string(index);
  throw std::logic_error("pass '" + pass_.name + "' used resource '" + what +
                         "' in execute() without declaring it in setup()");
}

const core::Image& PassContext::image(ImageHandle h) const {
  declared(ResourceKind::Image, h.index);
  return pool_.image(h.index);
}

const core::Buffer& PassContext::buffer(BufferHandle h) const {
  declared(ResourceKind::Buffer, h.index);
  return pool_.buffer(h.index);
}

VkImageLayout PassContext::layout(ImageHandle h) const {
  const AccessRecord& a = declared(ResourceKind::Image, h.index);
  switch (a.access) {
    case Access::Sampled:
      // Must match the compiler's choice (rendergraph/access_info): depth images
      // are sampled in the depth read-only layout.
      return core::is_depth_format(graph_.resources()[h.index].image.format) ? VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL
                                                                             : VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    case Access::StorageImageRead:
    case Access::StorageImageWrite:
    case Access::StorageImageReadWrite:
      return VK_IMAGE_LAYOUT_GENERAL;
    case Access::TransferSrc:
      return VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    case Access::TransferDst:
      return VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    case Access::DepthAttachmentRead:
      return VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL;
    case Access::DepthAttachmentWrite:
      return VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    default:
      return VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  }
}

}  // namespace skyglass::rg
