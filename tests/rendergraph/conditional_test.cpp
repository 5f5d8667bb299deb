// Conditional passes (PassBuilder::conditional_on, VK_EXT_conditional_rendering)
// in the renderer's sky-skipping shape: a classification pass reads the depth and
// writes a predicate; the sky-view table pass runs under it; lighting reads the
// table. The compiler orders the pass after the predicate's writer, keeps that
// writer only while the conditional pass runs, and derives the barrier into the
// conditional-rendering stage. Declaration mistakes are errors with their line.
#include "tests/rendergraph/rg_test_util.hpp"

namespace skyglass::rg::test {
namespace {

constexpr VkPipelineStageFlags2 kCompute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkPipelineStageFlags2 kConditional = VK_PIPELINE_STAGE_2_CONDITIONAL_RENDERING_BIT_EXT;
constexpr VkAccessFlags2 kStorageWrite = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
constexpr VkAccessFlags2 kConditionalRead = VK_ACCESS_2_CONDITIONAL_RENDERING_READ_BIT_EXT;
constexpr ResourceState kHostWritten{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_WRITE_BIT,
                                     VK_IMAGE_LAYOUT_UNDEFINED};

struct SkyShape {
  bool imported_predicate = true;  ///< host-cleared and read back (the renderer's way) or a transient
  uint64_t sky_view_key = 1;
};

// gbuffer -> sky_visibility (depth -> predicate) -> sky_view (cached, if predicate) -> lighting
void declare(RenderGraph& g, const SkyShape& shape) {
  const ImageHandle table =
      g.persistent_image(PersistentId("sky_view"), image2d(32, 16, VK_FORMAT_R32G32B32A32_SFLOAT));
  const ImageHandle hdr = g.import_image("hdr", image2d(16, 16, VK_FORMAT_R16G16B16A16_SFLOAT), {});
  BufferHandle predicate;
  if (shape.imported_predicate) predicate = g.import_buffer("sky_visible", BufferDesc{4}, kHostWritten, k_host_read);
  ImageHandle depth, table_v1;
  add(g, "gbuffer", PassType::Graphics, [&](PassBuilder& b) {
    depth = b.write(b.create_image("depth", image2d(16, 16, VK_FORMAT_D32_SFLOAT)), Access::DepthAttachmentWrite);
  });
  add(g, "sky_visibility", PassType::Compute, [&](PassBuilder& b) {
    b.read(depth, Access::Sampled);
    if (!shape.imported_predicate) predicate = b.create_buffer("sky_visible", BufferDesc{4});
    predicate = b.write(predicate, Access::StorageBufferWrite);
  });
  add(g, "sky_view", PassType::Compute, [&](PassBuilder& b) {
    b.conditional_on(predicate);
    table_v1 = b.write(table, Access::StorageImageWrite);
    b.set_cache_key(PersistentId("sky_view"), shape.sky_view_key);
  });
  add(g, "lighting", PassType::Graphics, [&](PassBuilder& b) {
    b.read(depth, Access::Sampled);
    b.read(table_v1, Access::Sampled);
    (void)b.write(hdr, Access::ColorAttachmentWrite);
  });
}

TEST(RgConditional, RunsAfterItsPredicateAndWaitsInTheConditionalRenderingStage) {
  RenderGraph g;
  declare(g, {});
  const CompiledGraph c = compile_ok(g);
  EXPECT_EQ(order_names(g, c), (std::vector<std::string>{"gbuffer", "sky_visibility", "sky_view", "lighting"}));
  const PassNode& sky_view = g.passes()[g.find_pass("sky_view")];
  ASSERT_TRUE(sky_view.conditional());
  EXPECT_EQ(sky_view.condition, g.find_resource("sky_visible"));
  EXPECT_EQ(sky_view.condition_version, 1u);
  EXPECT_FALSE(g.passes()[g.find_pass("lighting")].conditional());

  // The compute write of the predicate is made visible to the conditional-rendering read.
  const auto b = barrier(g, c, "sky_view", "sky_visible");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->kind, ResourceKind::Buffer);
  EXPECT_EQ(b->src, (ResourceState{kCompute, kStorageWrite, VK_IMAGE_LAYOUT_UNDEFINED}));
  EXPECT_EQ(b->dst, (ResourceState{kConditional, kConditionalRead, VK_IMAGE_LAYOUT_UNDEFINED}));
  const CompiledResource& predicate = res(g, c, "sky_visible");
  EXPECT_NE(predicate.buffer_usage & VK_BUFFER_USAGE_CONDITIONAL_RENDERING_BIT_EXT, 0u);
  EXPECT_NE(predicate.buffer_usage & VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, 0u);
  // The host reads it back after the frame: a final barrier from the last read into HOST.
  bool host_barrier = false;
  for (const Barrier& f : c.final_barriers)
    if (f.resource == g.find_resource("sky_visible")) {
      host_barrier = true;
      EXPECT_EQ(f.src.stages, kConditional);
      EXPECT_EQ(f.dst, k_host_read);
    }
  EXPECT_TRUE(host_barrier);
}

TEST(RgConditional, ThePredicateWriterIsCulledWithASkippedConditionalPass) {
  // A transient predicate: only the conditional pass needs its writer.
  const SkyShape shape{false, 7};
  RenderGraph first;
  declare(first, shape);
  const CompiledGraph c1 = compile_ok(first);
  EXPECT_EQ(order_names(first, c1), (std::vector<std::string>{"gbuffer", "sky_visibility", "sky_view", "lighting"}));

  CompileContext next;
  next.last_cache_keys[PersistentId("sky_view")] = shape.sky_view_key;
  next.persistent[PersistentId("sky_view")] = {res(first, c1, "sky_view").final_state, true};
  RenderGraph g;
  declare(g, shape);
  const CompiledGraph c = compile_ok(g, next);
  EXPECT_EQ(names_of(g, c.skipped_cached), (std::vector<std::string>{"sky_view"}));
  EXPECT_EQ(names_of(g, c.culled), (std::vector<std::string>{"sky_visibility"}));
  EXPECT_EQ(order_names(g, c), (std::vector<std::string>{"gbuffer", "lighting"}));
  EXPECT_FALSE(res(g, c, "sky_visible").used);
}

TEST(RgConditional, DotDumpDoubleFramesTheConditionalPassAndNamesItsPredicate) {
  RenderGraph g;
  declare(g, {});
  const std::string dot = compile_ok(g).to_dot(g);
  EXPECT_NE(dot.find("\"pass:sky_view\" [shape=box, peripheries=2, label=\"2: sky_view\\nif sky_visible != 0\"]"),
            std::string::npos)
      << dot;
  EXPECT_NE(dot.find("\"res:sky_visible\" -> \"pass:sky_view\" [label=\"conditional rendering read v1\"]"),
            std::string::npos)
      << dot;
  EXPECT_EQ(dot.find("\"pass:lighting\" [shape=box, peripheries"), std::string::npos);
}

std::string at(uint32_t line) { return "(tests/rendergraph/conditional_test.cpp:" + std::to_string(line) + ")"; }

TEST(RgConditional, DeclarationMistakesAreReportedWithTheirLine) {
  RenderGraph g;
  const BufferHandle predicate = g.import_buffer("predicate", BufferDesc{8}, kHostWritten);
  const ImageHandle image = g.import_image("image", image2d(4, 4, VK_FORMAT_R8G8B8A8_UNORM), {});
  uint32_t transfer_line = 0, twice_line = 0, offset_line = 0, read_line = 0, image_line = 0;
  add(g, "copy", PassType::Transfer, [&](PassBuilder& b) {
    transfer_line = __LINE__ + 1;
    b.conditional_on(predicate);
    b.set_side_effect();
  });
  add(g, "twice", PassType::Compute, [&](PassBuilder& b) {
    b.conditional_on(predicate);
    twice_line = __LINE__ + 1;
    b.conditional_on(predicate, 4);
    b.set_side_effect();
  });
  add(g, "offset", PassType::Compute, [&](PassBuilder& b) {
    offset_line = __LINE__ + 1;
    b.conditional_on(predicate, 6);
    b.set_side_effect();
  });
  add(g, "read", PassType::Compute, [&](PassBuilder& b) {
    read_line = __LINE__ + 1;
    b.read(predicate, Access::ConditionalRenderingRead);
    b.set_side_effect();
  });
  add(g, "image", PassType::Compute, [&](PassBuilder& b) {
    image_line = __LINE__ + 1;
    b.conditional_on(BufferHandle{image.index, 0});
    b.set_side_effect();
  });
  const CompileResult r = compile(g);
  ASSERT_FALSE(r.ok());
  ASSERT_EQ(r.errors.size(), 5u) << r.error_text();
  const auto find = [&](const std::string& pass) -> const CompileError& {
    for (const CompileError& e : r.errors)
      if (e.pass == pass) return e;
    ADD_FAILURE() << "no error for " << pass << ":\n" << r.error_text();
    return r.errors.front();
  };
  EXPECT_NE(find("copy").message.find("transfer pass"), std::string::npos) << find("copy").message;
  EXPECT_NE(find("copy").message.find(at(transfer_line)), std::string::npos) << find("copy").message;
  EXPECT_NE(find("twice").message.find("twice"), std::string::npos);
  EXPECT_NE(find("twice").message.find(at(twice_line)), std::string::npos) << find("twice").message;
  EXPECT_EQ(find("offset").resource, "predicate");
  EXPECT_NE(find("offset").message.find("multiple of 4"), std::string::npos);
  EXPECT_NE(find("offset").message.find(at(offset_line)), std::string::npos);
  EXPECT_NE(find("read").message.find("conditional_on()"), std::string::npos) << find("read").message;
  EXPECT_NE(find("read").message.find(at(read_line)), std::string::npos);
  EXPECT_EQ(find("image").kind, CompileErrorKind::InvalidHandle);
  EXPECT_NE(find("image").message.find(at(image_line)), std::string::npos) << find("image").message;
  for (const char* pass : {"copy", "offset", "read", "image"}) EXPECT_FALSE(g.passes()[g.find_pass(pass)].conditional()) << pass;
  EXPECT_TRUE(g.passes()[g.find_pass("twice")].conditional());
}

TEST(RgConditional, AStalePredicateIsAStaleHandle) {
  RenderGraph g;
  BufferHandle v0, v1;
  add(g, "classify", PassType::Compute, [&](PassBuilder& b) {
    v0 = b.create_buffer("predicate", BufferDesc{4});
    v1 = b.write(v0, Access::StorageBufferWrite);
    (void)b.write(v1, Access::StorageBufferWrite);
  });
  add(g, "sky", PassType::Compute, [&](PassBuilder& b) {
    b.conditional_on(v1);
    b.set_side_effect();
  });
  const CompileResult r = compile(g);
  ASSERT_FALSE(r.ok());
  ASSERT_EQ(r.errors.size(), 1u) << r.error_text();
  EXPECT_EQ(r.errors.front().kind, CompileErrorKind::StaleHandle);
  EXPECT_EQ(r.errors.front().access, "conditional rendering read");
}

}  // namespace
}  // namespace skyglass::rg::test
