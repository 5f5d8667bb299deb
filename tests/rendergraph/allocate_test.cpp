// Lifetimes, usage flags and alias groups of transients.
#include "rendergraph/access_info.hpp"
#include "tests/rendergraph/rg_test_util.hpp"

namespace skyglass::rg::test {
namespace {

// p1 writes t1; p2 reads t1, writes t2; p3 reads t2, writes t3; p4 reads t3.
// Lifetimes: t1 [0..1], t2 [1..2], t3 [2..3]: t1 and t3 do not overlap.
void chain(RenderGraph& g, const ImageDesc& d1, const ImageDesc& d3) {
  const ImageDesc d2 = image2d(32, 32, VK_FORMAT_R16G16B16A16_SFLOAT);
  ImageHandle t1, t2, t3;
  add(g, "p1", PassType::Graphics, [&](PassBuilder& b) {
    t1 = b.write(b.create_image("t1", d1), Access::ColorAttachmentWrite);
  });
  add(g, "p2", PassType::Graphics, [&](PassBuilder& b) {
    b.read(t1, Access::Sampled);
    t2 = b.write(b.create_image("t2", d2), Access::ColorAttachmentWrite);
  });
  add(g, "p3", PassType::Graphics, [&](PassBuilder& b) {
    b.read(t2, Access::Sampled);
    t3 = b.write(b.create_image("t3", d3), Access::ColorAttachmentWrite);
  });
  add(g, "p4", PassType::Transfer, [&](PassBuilder& b) {
    b.read(t3, Access::TransferSrc);
    b.set_side_effect();
  });
}

TEST(RgAllocate, LifetimesArePositionsInTheOrder) {
  RenderGraph g;
  chain(g, image2d(32, 32, VK_FORMAT_R8G8B8A8_UNORM), image2d(32, 32, VK_FORMAT_R8G8B8A8_UNORM));
  const CompiledGraph c = compile_ok(g);
  EXPECT_EQ(res(g, c, "t1").first_use, 0u);
  EXPECT_EQ(res(g, c, "t1").last_use, 1u);
  EXPECT_EQ(res(g, c, "t2").first_use, 1u);
  EXPECT_EQ(res(g, c, "t2").last_use, 2u);
  EXPECT_EQ(res(g, c, "t3").first_use, 2u);
  EXPECT_EQ(res(g, c, "t3").last_use, 3u);
  EXPECT_EQ(res(g, c, "t3").image_usage,
            static_cast<VkImageUsageFlags>(VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT));
}

TEST(RgAllocate, NonOverlappingTransientsShareAGroupOverlappingOnesDoNot) {
  RenderGraph g;
  const ImageDesc small = image2d(32, 32, VK_FORMAT_R8G8B8A8_UNORM);
  const ImageDesc big = image2d(64, 64, VK_FORMAT_R8G8B8A8_UNORM);
  chain(g, small, big);
  const CompiledGraph c = compile_ok(g);
  ASSERT_EQ(c.alias_groups.size(), 1u);
  const AliasGroup& group = c.alias_groups[0];
  EXPECT_EQ(group.resources, (std::vector<uint32_t>{g.find_resource("t1"), g.find_resource("t3")}));
  EXPECT_EQ(group.size_estimate, estimate_bytes(big));
  EXPECT_EQ(group.size_estimate, 64u * 64u * 4u);
  EXPECT_EQ(res(g, c, "t1").alias_group, 0);
  EXPECT_EQ(res(g, c, "t3").alias_group, 0);
  EXPECT_EQ(res(g, c, "t2").alias_group, -1);  // overlaps both
}

TEST(RgAllocate, HandoffBarrierWaitsForThePreviousMemberAndDiscardsContents) {
  RenderGraph g;
  chain(g, image2d(32, 32, VK_FORMAT_R8G8B8A8_UNORM), image2d(32, 32, VK_FORMAT_R8G8B8A8_UNORM));
  const CompiledGraph c = compile_ok(g);
  const auto b = barrier(g, c, "p3", "t3");
  ASSERT_TRUE(b);
  EXPECT_TRUE(b->alias_handoff);
  EXPECT_EQ(b->alias_previous, g.find_resource("t1"));
  // t1 was last sampled by p2's fragment shader.
  EXPECT_EQ(b->src, (ResourceState{VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_NONE,
                                   VK_IMAGE_LAYOUT_UNDEFINED}));
  EXPECT_EQ(b->dst, (ResourceState{VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                   VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL}));
  const auto first = barrier(g, c, "p1", "t1");
  ASSERT_TRUE(first);
  EXPECT_FALSE(first->alias_handoff);  // the first member owns fresh memory
}

TEST(RgAllocate, ImagesAndBuffersNeverShareAGroup) {
  RenderGraph g;
  ImageHandle img;
  BufferHandle buf;
  add(g, "p1", PassType::Graphics, [&](PassBuilder& b) {
    img = b.write(b.create_image("img", image2d(8, 8, VK_FORMAT_R8G8B8A8_UNORM)), Access::ColorAttachmentWrite);
  });
  add(g, "p2", PassType::Transfer, [&](PassBuilder& b) {
    b.read(img, Access::TransferSrc);
    buf = b.write(b.create_buffer("buf", BufferDesc{256}), Access::TransferDst);
  });
  add(g, "p3", PassType::Transfer, [&](PassBuilder& b) {
    b.read(buf, Access::TransferSrc);
    (void)b.write(b.create_buffer("buf2", BufferDesc{512}), Access::TransferDst);
    b.set_side_effect();
  });
  const CompiledGraph c = compile_ok(g);
  // img [0..1] and buf2 [2..2] do not overlap, but one is an image.
  EXPECT_EQ(res(g, c, "img").alias_group, -1);
  EXPECT_EQ(res(g, c, "buf2").alias_group, -1);
  EXPECT_TRUE(c.alias_groups.empty());
}

TEST(RgAllocate, BuffersAliasWithAHandoffBarrier) {
  RenderGraph g;
  BufferHandle a, b2;
  add(g, "p1", PassType::Compute, [&](PassBuilder& b) {
    a = b.write(b.create_buffer("a", BufferDesc{1000}), Access::StorageBufferWrite);
  });
  add(g, "p2", PassType::Compute, [&](PassBuilder& b) {
    b.read(a, Access::StorageBufferRead);
    b2 = b.write(b.create_buffer("b", BufferDesc{10}), Access::StorageBufferWrite);
  });
  add(g, "p3", PassType::Compute, [&](PassBuilder& b) {
    b.read(b2, Access::StorageBufferRead);
    (void)b.write(b.create_buffer("c", BufferDesc{4000}), Access::StorageBufferWrite);
    b.set_side_effect();
  });
  const CompiledGraph c = compile_ok(g);
  ASSERT_EQ(c.alias_groups.size(), 1u);
  EXPECT_EQ(c.alias_groups[0].resources, (std::vector<uint32_t>{g.find_resource("a"), g.find_resource("c")}));
  EXPECT_EQ(c.alias_groups[0].size_estimate, 4000u);
  const auto h = barrier(g, c, "p3", "c");
  ASSERT_TRUE(h);  // a fresh buffer's first write needs none, an aliased one does
  EXPECT_TRUE(h->alias_handoff);
  EXPECT_EQ(h->src.stages, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
}

TEST(RgAllocate, PersistentAndImportedResourcesAreNeverAliased) {
  RenderGraph g;
  const ImageHandle lut = g.persistent_image(PersistentId("lut"), image2d(8, 8, VK_FORMAT_R8G8B8A8_UNORM));
  const ImageHandle out = g.import_image("out", image2d(8, 8, VK_FORMAT_R8G8B8A8_UNORM), ResourceState{});
  add(g, "p1", PassType::Compute, [&](PassBuilder& b) { (void)b.write(lut, Access::StorageImageWrite); });
  add(g, "p2", PassType::Compute, [&](PassBuilder& b) { (void)b.write(out, Access::StorageImageWrite); });
  const CompiledGraph c = compile_ok(g);
  EXPECT_TRUE(c.alias_groups.empty());
  EXPECT_EQ(res(g, c, "lut").alias_group, -1);
  EXPECT_EQ(res(g, c, "out").alias_group, -1);
}

}  // namespace
}  // namespace skyglass::rg::test
