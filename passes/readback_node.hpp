#pragma once
// Readback pass: copies finished images into host-visible buffers owned by the
// caller (imported into the graph), so the frame can leave the GPU. It is the
// graph's side effect: everything it reads survives culling.
#include "rendergraph/graph.hpp"

#include <vector>

namespace skyglass::passes {

struct ReadbackCopy {
  rg::ImageHandle image;
  rg::BufferHandle buffer;  ///< imported, at least width*height*texel bytes
};

class ReadbackNode {
 public:
  void add(rg::RenderGraph& graph, const std::vector<ReadbackCopy>& copies) const;
};

}  // namespace skyglass::passes
