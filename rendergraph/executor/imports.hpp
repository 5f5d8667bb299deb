#pragma once
// Importing a resource owned outside the graph takes the resource itself: the
// graph resource is named after it (core::Buffer::name(), core::Image::name()),
// described from it, and bound to it for this graph only. There is no second
// registration by name, so a name cannot disagree and nothing is remembered past
// the frame: the caller keeps the object alive until the graph has executed.
#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "rendergraph/graph.hpp"

#include <optional>
#include "rendergraph/source_location.hpp"

namespace skyglass::rg {

/// Imports `buffer` in `initial` state; `final` as in RenderGraph::import_buffer.
BufferHandle import_buffer(RenderGraph& graph, const core::Buffer& buffer, ResourceState initial,
                           std::optional<ResourceState> final = std::nullopt,
                           SourceLocation where = SourceLocation::current());
/// Imports `image` (all its mips and layers) in `initial` state.
ImageHandle import_image(RenderGraph& graph, const core::Image& image, ResourceState initial,
                         std::optional<ResourceState> final = std::nullopt,
                         SourceLocation where = SourceLocation::current());

/// The physical object bound to an imported resource of an executable graph
/// (null in a graph declared without a device, e.g. for a CPU test).
const core::Buffer* imported_buffer(const ResourceNode& node);
const core::Image* imported_image(const ResourceNode& node);

}  // namespace skyglass::rg
