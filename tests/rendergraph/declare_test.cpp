// Declaration: handles, versions and what a pass records.
#include "tests/rendergraph/rg_test_util.hpp"

namespace skyglass::rg::test {
namespace {

TEST(RgDeclare, WriteReturnsNextVersionReadReturnsSameHandle) {
  RenderGraph g;
  struct Data {
    ImageHandle created, written, read;
  };
  const Data& d = g.add_pass<Data>(
      "gbuffer", PassType::Graphics,
      [](PassBuilder& b, Data& data) {
        data.created = b.create_image("albedo", image2d(8, 8, VK_FORMAT_R8G8B8A8_UNORM));
        data.written = b.write(data.created, Access::ColorAttachmentWrite);
        data.read = b.read(data.written, Access::TransferSrc);
      },
      [](const Data&, PassContext&) {});
  EXPECT_EQ(d.created.version, 0u);
  EXPECT_EQ(d.written.version, 1u);
  EXPECT_EQ(d.written.index, d.created.index);
  EXPECT_EQ(d.read, d.written);
  ASSERT_EQ(g.passes().size(), 1u);
  const PassNode& p = g.passes()[0];
  ASSERT_EQ(p.accesses.size(), 2u);
  EXPECT_TRUE(p.accesses[0].write);
  EXPECT_EQ(p.accesses[0].version, 1u);  // the version the write produced
  EXPECT_FALSE(p.accesses[1].write);
  EXPECT_EQ(p.accesses[1].version, 1u);
  EXPECT_EQ(g.resources()[d.created.index].version, 1u);
  EXPECT_EQ(g.resources()[d.created.index].lifetime, Lifetime::Transient);
  ASSERT_EQ(g.resources()[d.created.index].producers.size(), 1u);
  EXPECT_EQ(g.resources()[d.created.index].producers[0], 0u);
  EXPECT_TRUE(g.declaration_errors().empty());
  EXPECT_TRUE(static_cast<bool>(p.execute));
}

TEST(RgDeclare, GraphLevelResourcesAndLookups) {
  RenderGraph g;
  const ResourceState initial{VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED};
  const ResourceState present{VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR};
  const ImageHandle sc = g.import_image("swapchain", image2d(4, 4, VK_FORMAT_B8G8R8A8_SRGB), initial, present);
  const BufferHandle lut = g.persistent_buffer(PersistentId("lut"), BufferDesc{64});
  EXPECT_EQ(g.find_resource("swapchain"), sc.index);
  EXPECT_EQ(g.find_resource("lut"), lut.index);
  EXPECT_EQ(g.find_resource("nope"), ImageHandle::k_invalid);
  EXPECT_EQ(g.resources()[sc.index].lifetime, Lifetime::Imported);
  EXPECT_TRUE(g.resources()[sc.index].has_final_state);
  EXPECT_EQ(g.resources()[sc.index].final_state, present);
  EXPECT_EQ(g.resources()[lut.index].lifetime, Lifetime::Persistent);
  add(g, "present", PassType::Graphics, [&](PassBuilder& b) {
    (void)b.write(sc, Access::ColorAttachmentWrite);
    b.run_after("nothing-yet");
  });
  EXPECT_EQ(g.find_pass("present"), 0u);
  EXPECT_EQ(g.find_pass("absent"), ImageHandle::k_invalid);
  ASSERT_EQ(g.passes()[0].run_after_where.size(), 1u);
}

TEST(RgDeclare, CacheKeyAndSideEffectAreRecorded) {
  RenderGraph g;
  add(g, "lut", PassType::Compute, [&](PassBuilder& b) {
    b.set_cache_key(PersistentId("lut"), 42);
    b.set_side_effect();
  });
  EXPECT_TRUE(g.passes()[0].cached());
  EXPECT_EQ(g.passes()[0].cache_id, PersistentId("lut"));
  EXPECT_EQ(g.passes()[0].cache_key, 42u);
  EXPECT_TRUE(g.passes()[0].side_effect);
}

}  // namespace
}  // namespace skyglass::rg::test
