// Barrier derivation, one transition per test, with hand-derived expectations.
#include "tests/rendergraph/rg_test_util.hpp"

namespace skyglass::rg::test {
namespace {

constexpr VkPipelineStageFlags2 kColorOut = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
constexpr VkPipelineStageFlags2 kFragment = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
constexpr VkPipelineStageFlags2 kCompute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkPipelineStageFlags2 kTransfer = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
constexpr VkPipelineStageFlags2 kTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkAccessFlags2 kSampled = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
constexpr VkAccessFlags2 kNone = VK_ACCESS_2_NONE;

const ImageDesc kImg = image2d(16, 16, VK_FORMAT_R8G8B8A8_UNORM);
const ImageDesc kDepth = image2d(16, 16, VK_FORMAT_D32_SFLOAT);

/// producer writes `first` into a new transient "img", consumer reads it as `second`.
CompiledGraph produce_consume(RenderGraph& g, const ImageDesc& desc, PassType producer_type,
                              Access first, PassType consumer_type, Access second,
                              Stage stage = Stage::None) {
  ImageHandle h;
  add(g, "producer", producer_type, [&](PassBuilder& b) {
    h = b.write(b.create_image("img", desc), first);
  });
  add(g, "consumer", consumer_type, [&](PassBuilder& b) {
    b.read(h, second, stage);
    b.set_side_effect();
  });
  return compile_ok(g);
}

TEST(RgBarriers, ColorAttachmentToSampled) {
  RenderGraph g;
  const CompiledGraph c = produce_consume(g, kImg, PassType::Graphics, Access::ColorAttachmentWrite,
                                          PassType::Graphics, Access::Sampled);
  const auto first = barrier(g, c, "producer", "img");
  ASSERT_TRUE(first);
  EXPECT_EQ(first->src, ResourceState{});  // a transient starts UNDEFINED
  EXPECT_EQ(first->dst, (ResourceState{kColorOut, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                                       VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL}));
  const auto b = barrier(g, c, "consumer", "img");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->kind, ResourceKind::Image);
  EXPECT_EQ(b->src, (ResourceState{kColorOut, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL}));
  EXPECT_EQ(b->dst, (ResourceState{kFragment, kSampled, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}));
  EXPECT_FALSE(b->alias_handoff);
  EXPECT_EQ(res(g, c, "img").final_state, b->dst);
}

TEST(RgBarriers, StorageWriteToStorageReadStaysGeneralButSynchronizes) {
  RenderGraph g;
  const CompiledGraph c = produce_consume(g, kImg, PassType::Compute, Access::StorageImageWrite,
                                          PassType::Compute, Access::StorageImageRead);
  const auto b = barrier(g, c, "consumer", "img");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->src, (ResourceState{kCompute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL}));
  EXPECT_EQ(b->dst, (ResourceState{kCompute, VK_ACCESS_2_SHADER_STORAGE_READ_BIT, VK_IMAGE_LAYOUT_GENERAL}));
}

TEST(RgBarriers, DepthWriteThenDepthReadThenSampled) {
  RenderGraph g;
  ImageHandle depth;
  add(g, "a.depth", PassType::Graphics, [&](PassBuilder& b) {
    depth = b.write(b.create_image("depth", kDepth), Access::DepthAttachmentWrite);
  });
  add(g, "b.test", PassType::Graphics, [&](PassBuilder& b) {
    b.read(depth, Access::DepthAttachmentRead);
    b.set_side_effect();
  });
  add(g, "c.sample", PassType::Graphics, [&](PassBuilder& b) {
    b.read(depth, Access::Sampled);
    b.set_side_effect();
  });
  const CompiledGraph c = compile_ok(g);
  ASSERT_EQ(order_names(g, c), (std::vector<std::string>{"a.depth", "b.test", "c.sample"}));
  const auto w = barrier(g, c, "a.depth", "depth");
  ASSERT_TRUE(w);
  EXPECT_EQ(w->dst.layout, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  const auto r = barrier(g, c, "b.test", "depth");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->src, (ResourceState{kTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                                   VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL}));
  EXPECT_EQ(r->dst, (ResourceState{kTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT,
                                   VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL}));
  // Same layout for sampling, but the fragment stage has not seen the depth
  // write yet: an execution+visibility barrier chained through the depth tests.
  const auto s = barrier(g, c, "c.sample", "depth");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->src, (ResourceState{kTests, kNone, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL}));
  EXPECT_EQ(s->dst, (ResourceState{kFragment, kSampled, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL}));
}

TEST(RgBarriers, DepthTestAndSampleInOnePassShareTheReadOnlyLayout) {
  RenderGraph g;
  ImageHandle depth;
  add(g, "a.depth", PassType::Graphics, [&](PassBuilder& b) {
    depth = b.write(b.create_image("depth", kDepth), Access::DepthAttachmentWrite);
  });
  add(g, "b.decals", PassType::Graphics, [&](PassBuilder& b) {
    b.read(depth, Access::DepthAttachmentRead);
    b.read(depth, Access::Sampled);
    b.set_side_effect();
  });
  const CompiledGraph c = compile_ok(g);
  const CompiledPass* p = find_pass(g, c, "b.decals");
  ASSERT_EQ(p->barriers.size(), 1u);  // two accesses, one merged barrier
  EXPECT_EQ(p->barriers[0].dst,
            (ResourceState{kTests | kFragment, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | kSampled,
                           VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL}));
}

TEST(RgBarriers, DepthStencilFormatUsesCombinedLayouts) {
  RenderGraph g;
  const CompiledGraph c = produce_consume(g, image2d(16, 16, VK_FORMAT_D24_UNORM_S8_UINT), PassType::Graphics,
                                          Access::DepthAttachmentWrite, PassType::Graphics, Access::Sampled);
  const auto b = barrier(g, c, "consumer", "img");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->src.layout, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
  EXPECT_EQ(b->dst.layout, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
}

TEST(RgBarriers, TransferDstToSampled) {
  RenderGraph g;
  const CompiledGraph c = produce_consume(g, kImg, PassType::Transfer, Access::TransferDst,
                                          PassType::Graphics, Access::Sampled);
  const auto b = barrier(g, c, "consumer", "img");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->src, (ResourceState{kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL}));
  EXPECT_EQ(b->dst, (ResourceState{kFragment, kSampled, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}));
}

TEST(RgBarriers, ComputeWriteToFragmentRead) {
  RenderGraph g;
  const CompiledGraph c = produce_consume(g, kImg, PassType::Compute, Access::StorageImageWrite,
                                          PassType::Graphics, Access::Sampled, Stage::Fragment);
  const auto b = barrier(g, c, "consumer", "img");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->src, (ResourceState{kCompute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL}));
  EXPECT_EQ(b->dst, (ResourceState{kFragment, kSampled, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}));
}

TEST(RgBarriers, ComputeWrittenBufferReadAsVertexAndIndirect) {
  RenderGraph g;
  BufferHandle h;
  add(g, "cull", PassType::Compute, [&](PassBuilder& b) {
    h = b.write(b.create_buffer("draws", BufferDesc{1024}), Access::StorageBufferWrite);
  });
  add(g, "draw", PassType::Graphics, [&](PassBuilder& b) {
    b.read(h, Access::VertexBuffer);
    b.read(h, Access::IndirectBuffer);
    b.set_side_effect();
  });
  const CompiledGraph c = compile_ok(g);
  EXPECT_TRUE(find_pass(g, c, "cull")->barriers.empty());  // first write of a fresh buffer
  const auto b = barrier(g, c, "draw", "draws");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->kind, ResourceKind::Buffer);
  // Only the write bit needs making available; the read half of STORAGE_READ|WRITE is dropped.
  EXPECT_EQ(b->src, (ResourceState{kCompute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED}));
  EXPECT_EQ(b->dst.stages, VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT);
  EXPECT_EQ(b->dst.access, VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
  EXPECT_EQ(res(g, c, "draws").buffer_usage,
            static_cast<VkBufferUsageFlags>(VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT |
                                            VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT));
}

TEST(RgBarriers, ReadAfterReadInTheSameStageNeedsNoBarrier) {
  RenderGraph g;
  ImageHandle h;
  add(g, "a.write", PassType::Graphics, [&](PassBuilder& b) {
    h = b.write(b.create_image("img", kImg), Access::ColorAttachmentWrite);
  });
  for (const char* name : {"b.read", "c.read"})
    add(g, name, PassType::Graphics, [&](PassBuilder& b) {
      b.read(h, Access::Sampled);
      b.set_side_effect();
    });
  const CompiledGraph c = compile_ok(g);
  EXPECT_TRUE(barrier(g, c, "b.read", "img"));
  EXPECT_FALSE(barrier(g, c, "c.read", "img"));
}

TEST(RgBarriers, ReadInANewStageAfterASynchronizedReadGetsItsOwnBarrier) {
  RenderGraph g;
  ImageHandle h;
  add(g, "a.write", PassType::Compute, [&](PassBuilder& b) {
    h = b.write(b.create_image("img", kImg), Access::StorageImageWrite);
  });
  add(g, "b.compute", PassType::Compute, [&](PassBuilder& b) {
    b.read(h, Access::StorageImageRead);
    b.set_side_effect();
  });
  add(g, "c.fragment", PassType::Graphics, [&](PassBuilder& b) {
    b.read(h, Access::StorageImageRead);
    b.set_side_effect();
  });
  const CompiledGraph c = compile_ok(g);
  const auto b = barrier(g, c, "c.fragment", "img");
  ASSERT_TRUE(b);  // same GENERAL layout, but the write is not yet visible to fragment
  EXPECT_EQ(b->src, (ResourceState{kCompute, kNone, VK_IMAGE_LAYOUT_GENERAL}));
  EXPECT_EQ(b->dst, (ResourceState{kFragment, VK_ACCESS_2_SHADER_STORAGE_READ_BIT, VK_IMAGE_LAYOUT_GENERAL}));
}

TEST(RgBarriers, WriteAfterReadIsAnExecutionDependency) {
  RenderGraph g;
  ImageHandle v1, v2;
  add(g, "a.draw", PassType::Graphics, [&](PassBuilder& b) {
    v1 = b.write(b.create_image("img", kImg), Access::ColorAttachmentWrite);
  });
  add(g, "b.sample", PassType::Graphics, [&](PassBuilder& b) {
    b.read(v1, Access::Sampled);
    b.set_side_effect();
  });
  add(g, "c.redraw", PassType::Graphics, [&](PassBuilder& b) {
    v2 = b.write(v1, Access::ColorAttachmentWrite);
    b.set_side_effect();
  });
  const CompiledGraph c = compile_ok(g);
  const auto b = barrier(g, c, "c.redraw", "img");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->src, (ResourceState{kFragment, kNone, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}));
  EXPECT_EQ(b->dst, (ResourceState{kColorOut, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL}));
}

TEST(RgBarriers, BufferWriteAfterReadAndWriteAfterWrite) {
  RenderGraph g;
  BufferHandle v1, v2;
  add(g, "a.upload", PassType::Transfer, [&](PassBuilder& b) {
    v1 = b.write(b.create_buffer("ubo", BufferDesc{256}), Access::TransferDst);
  });
  add(g, "b.simulate", PassType::Compute, [&](PassBuilder& b) {
    v2 = b.write(v1, Access::StorageBufferWrite);
  });
  add(g, "c.draw", PassType::Graphics, [&](PassBuilder& b) {
    b.read(v2, Access::UniformBuffer, Stage::Vertex);
    b.set_side_effect();
  });
  add(g, "d.clear", PassType::Transfer, [&](PassBuilder& b) {
    (void)b.write(v2, Access::TransferDst);
    b.set_side_effect();
  });
  const CompiledGraph c = compile_ok(g);
  const auto waw = barrier(g, c, "b.simulate", "ubo");
  ASSERT_TRUE(waw);
  EXPECT_EQ(waw->src, (ResourceState{kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED}));
  const auto raw = barrier(g, c, "c.draw", "ubo");
  ASSERT_TRUE(raw);
  EXPECT_EQ(raw->dst, (ResourceState{VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, VK_ACCESS_2_UNIFORM_READ_BIT,
                                     VK_IMAGE_LAYOUT_UNDEFINED}));
  const auto war = barrier(g, c, "d.clear", "ubo");
  ASSERT_TRUE(war);
  EXPECT_EQ(war->src, (ResourceState{VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, kNone, VK_IMAGE_LAYOUT_UNDEFINED}));
  EXPECT_EQ(war->dst, (ResourceState{kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED}));
}

TEST(RgBarriers, ImportedImageStartsInItsInitialStateAndLeavesInItsFinalState) {
  RenderGraph g;
  const ResourceState acquired{kColorOut, kNone, VK_IMAGE_LAYOUT_UNDEFINED};
  const ResourceState present{VK_PIPELINE_STAGE_2_NONE, kNone, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR};
  const ImageHandle sc = g.import_image("swapchain", kImg, acquired, present);
  add(g, "draw", PassType::Graphics, [&](PassBuilder& b) {
    (void)b.write(sc, Access::ColorAttachmentWrite);
  });
  const CompiledGraph c = compile_ok(g);
  const auto b = barrier(g, c, "draw", "swapchain");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->src, acquired);  // wait for the acquire semaphore's stage
  EXPECT_EQ(b->dst.layout, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  ASSERT_EQ(c.final_barriers.size(), 1u);
  EXPECT_EQ(c.final_barriers[0].resource, sc.index);
  EXPECT_EQ(c.final_barriers[0].src, (ResourceState{kColorOut, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                                                    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL}));
  EXPECT_EQ(c.final_barriers[0].dst, present);
  EXPECT_EQ(res(g, c, "swapchain").final_state, present);
}

TEST(RgBarriers, ImportedFinalBarrierOnlyWhenNeeded) {
  RenderGraph g;
  const ResourceState ready{kFragment, kSampled, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  const ImageHandle tex = g.import_image("texture", kImg, ready, ready);
  const ImageHandle other = g.import_image("untouched", kImg, ready,
                                           ResourceState{kCompute, kSampled, VK_IMAGE_LAYOUT_GENERAL});
  (void)other;
  add(g, "draw", PassType::Graphics, [&](PassBuilder& b) {
    b.read(tex, Access::Sampled);
    b.set_side_effect();
  });
  const CompiledGraph c = compile_ok(g);
  EXPECT_TRUE(find_pass(g, c, "draw")->barriers.empty());  // already readable, nothing written
  ASSERT_EQ(c.final_barriers.size(), 1u);                    // "texture" stays as it is
  EXPECT_EQ(c.final_barriers[0].resource, g.find_resource("untouched"));
  EXPECT_EQ(c.final_barriers[0].src, (ResourceState{kFragment, kNone, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}));
  EXPECT_EQ(c.final_barriers[0].dst.layout, VK_IMAGE_LAYOUT_GENERAL);
}

TEST(RgBarriers, PersistentStateComesFromTheContext) {
  const ResourceState last_frame{kFragment, kSampled, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  for (const bool valid : {true, false}) {
    RenderGraph g;
    const ImageHandle lut = g.persistent_image(PersistentId("lut"), kImg);
    add(g, "bake", PassType::Compute, [&](PassBuilder& b) {
      (void)b.write(lut, Access::StorageImageWrite);
    });
    CompileContext ctx;
    ctx.persistent[PersistentId("lut")] = {last_frame, valid};
    const CompiledGraph c = compile_ok(g, ctx);
    const auto b = barrier(g, c, "bake", "lut");
    ASSERT_TRUE(b);
    if (valid)
      EXPECT_EQ(b->src, (ResourceState{kFragment, kNone, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}));
    else
      EXPECT_EQ(b->src, ResourceState{});
    EXPECT_EQ(b->dst, (ResourceState{kCompute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL}));
    EXPECT_EQ(res(g, c, "lut").final_state, b->dst);
  }
}

TEST(RgBarriers, ReadAndWriteOfOneImageInOnePassMergeIntoOneBarrier) {
  RenderGraph g;
  ImageHandle v1;
  add(g, "a.init", PassType::Compute, [&](PassBuilder& b) {
    v1 = b.write(b.create_image("img", kImg), Access::StorageImageWrite);
  });
  add(g, "b.update", PassType::Compute, [&](PassBuilder& b) {
    b.read(v1, Access::StorageImageRead);
    (void)b.write(v1, Access::StorageImageWrite);
    b.set_side_effect();
  });
  const CompiledGraph c = compile_ok(g);
  const CompiledPass* p = find_pass(g, c, "b.update");
  ASSERT_EQ(p->barriers.size(), 1u);
  EXPECT_EQ(p->barriers[0].src, (ResourceState{kCompute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL}));
  EXPECT_EQ(p->barriers[0].dst.access,
            VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

}  // namespace
}  // namespace skyglass::rg::test
