#include "rendergraph/executor/pass_context.hpp"

#include "rendergraph/access_info.hpp"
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
  // The compiler's own access table, so a descriptor's layout can never
  // disagree with the layout the barriers put the image in.
  const AccessRecord& a = declared(ResourceKind::Image, h.index);
  return access_info(a.access, a.stages, pass_.type, graph_.resources()[h.index].image.format).layout;
}

}  // namespace skyglass::rg
