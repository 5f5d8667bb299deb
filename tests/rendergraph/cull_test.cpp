// Culling: only work that reaches an output (side effect, imported, persistent) runs.
#include "tests/rendergraph/rg_test_util.hpp"

namespace skyglass::rg::test {
namespace {

const ImageDesc kImg = image2d(16, 16, VK_FORMAT_R8G8B8A8_UNORM);

TEST(RgCull, UnconsumedPassIsCulledAndItsResourceUnused) {
  RenderGraph g;
  add(g, "debug", PassType::Graphics, [&](PassBuilder& b) {
    (void)b.write(b.create_image("debug.target", kImg), Access::ColorAttachmentWrite);
  });
  add(g, "main", PassType::Compute, [&](PassBuilder& b) { b.set_side_effect(); });
  const CompiledGraph c = compile_ok(g);
  EXPECT_EQ(order_names(g, c), (std::vector<std::string>{"main"}));
  EXPECT_EQ(names_of(g, c.culled), (std::vector<std::string>{"debug"}));
  EXPECT_FALSE(res(g, c, "debug.target").used);
  EXPECT_EQ(res(g, c, "debug.target").image_usage, 0u);
}

TEST(RgCull, SideEffectPassIsKeptWithEverythingItNeeds) {
  RenderGraph g;
  ImageHandle a;
  add(g, "producer", PassType::Graphics, [&](PassBuilder& b) {
    a = b.write(b.create_image("a", kImg), Access::ColorAttachmentWrite);
  });
  add(g, "readback", PassType::Transfer, [&](PassBuilder& b) {
    b.read(a, Access::TransferSrc);
    b.set_side_effect();
  });
  const CompiledGraph c = compile_ok(g);
  EXPECT_EQ(order_names(g, c), (std::vector<std::string>{"producer", "readback"}));
  EXPECT_TRUE(c.culled.empty());
  EXPECT_TRUE(res(g, c, "a").used);
}

TEST(RgCull, ChainFeedingNothingIsCulledWhole) {
  RenderGraph g;
  ImageHandle a;
  add(g, "chain.1", PassType::Graphics, [&](PassBuilder& b) {
    a = b.write(b.create_image("chain.a", kImg), Access::ColorAttachmentWrite);
  });
  add(g, "chain.2", PassType::Graphics, [&](PassBuilder& b) {
    b.read(a, Access::Sampled);
    (void)b.write(b.create_image("chain.b", kImg), Access::ColorAttachmentWrite);
  });
  add(g, "kept", PassType::Compute, [&](PassBuilder& b) { b.set_side_effect(); });
  const CompiledGraph c = compile_ok(g);
  EXPECT_EQ(order_names(g, c), (std::vector<std::string>{"kept"}));
  EXPECT_EQ(names_of(g, c.culled), (std::vector<std::string>{"chain.1", "chain.2"}));
  EXPECT_FALSE(res(g, c, "chain.a").used);
  EXPECT_FALSE(res(g, c, "chain.b").used);
}

TEST(RgCull, WritersOfImportedAndPersistentResourcesAreRoots) {
  RenderGraph g;
  const ImageHandle out = g.import_image("swapchain", kImg, ResourceState{});
  const BufferHandle history = g.persistent_buffer(PersistentId("history"), BufferDesc{256});
  add(g, "present", PassType::Graphics, [&](PassBuilder& b) {
    (void)b.write(out, Access::ColorAttachmentWrite);
  });
  add(g, "accumulate", PassType::Compute, [&](PassBuilder& b) {
    (void)b.write(history, Access::StorageBufferWrite);
  });
  const CompiledGraph c = compile_ok(g);
  EXPECT_EQ(order_names(g, c), (std::vector<std::string>{"accumulate", "present"}));
  EXPECT_TRUE(c.culled.empty());
}

TEST(RgCull, ReaderOfAKeptResourceIsCulledWhenNothingNeedsIt) {
  RenderGraph g;
  ImageHandle a;
  add(g, "producer", PassType::Graphics, [&](PassBuilder& b) {
    a = b.write(b.create_image("a", kImg), Access::ColorAttachmentWrite);
  });
  add(g, "consumer", PassType::Transfer, [&](PassBuilder& b) {
    b.read(a, Access::TransferSrc);
    b.set_side_effect();
  });
  add(g, "visualize", PassType::Graphics, [&](PassBuilder& b) {
    b.read(a, Access::Sampled);
    (void)b.write(b.create_image("vis", kImg), Access::ColorAttachmentWrite);
  });
  const CompiledGraph c = compile_ok(g);
  EXPECT_EQ(names_of(g, c.culled), (std::vector<std::string>{"visualize"}));
  // Usage comes from executed passes only: the culled sampled read adds nothing.
  EXPECT_EQ(res(g, c, "a").image_usage,
            static_cast<VkImageUsageFlags>(VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT));
  EXPECT_FALSE(res(g, c, "vis").used);
}

}  // namespace
}  // namespace skyglass::rg::test
