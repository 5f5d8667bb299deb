#include "passes/readback_node.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "rendergraph/executor/pass_context.hpp"

namespace skyglass::passes {

void ReadbackNode::add(rg::RenderGraph& graph, const std::vector<ReadbackCopy>& copies) const {
  struct Data {
    std::vector<ReadbackCopy> copies;
  };
  graph.add_pass<Data>(
      "readback", rg::PassType::Transfer,
      [&](rg::PassBuilder& b, Data& d) {
        for (const ReadbackCopy& c : copies) {
          ReadbackCopy declared;
          declared.image = b.read(c.image, rg::Access::TransferSrc);
          declared.buffer = b.write(c.buffer, rg::Access::TransferDst);
          d.copies.push_back(declared);
        }
        b.set_side_effect();
      },
      [](const Data& d, rg::PassContext& pc) {
        for (const ReadbackCopy& c : d.copies) {
          const core::Image& image = pc.image(c.image);
          VkBufferImageCopy region{};
          region.imageSubresource = {image.aspect(), 0, 0, 1};
          region.imageExtent = image.extent();
          vkCmdCopyImageToBuffer(pc.cmd(), image.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                 pc.buffer(c.buffer).handle(), 1, &region);
        }
      });
}

}  // namespace skyglass::passes
