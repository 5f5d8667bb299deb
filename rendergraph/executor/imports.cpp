#include "rendergraph/executor/imports.hpp"

namespace skyglass::rg {

BufferHandle import_buffer(RenderGraph& graph, const core::Buffer& buffer, ResourceState initial,
                           std::optional<ResourceState> final, SourceLocation where) {
  const BufferHandle h = graph.import_buffer(buffer.name(), BufferDesc{buffer.size()}, initial, final, where);
  graph.bind_import(h.index, &buffer);
  return h;
}

ImageHandle import_image(RenderGraph& graph, const core::Image& image, ResourceState initial,
                         std::optional<ResourceState> final, SourceLocation where) {
  const VkExtent3D e = image.extent();
  const ImageDesc desc{e.width, e.height, e.depth, image.mip_levels(), image.array_layers(), image.format()};
  const ImageHandle h = graph.import_image(image.name(), desc, initial, final, where);
  graph.bind_import(h.index, &image);
  return h;
}

const core::Buffer* imported_buffer(const ResourceNode& node) {
  return node.kind == ResourceKind::Buffer ? static_cast<const core::Buffer*>(node.physical) : nullptr;
}

const core::Image* imported_image(const ResourceNode& node) {
  return node.kind == ResourceKind::Image ? static_cast<const core::Image*>(node.physical) : nullptr;
}

}  // namespace skyglass::rg
