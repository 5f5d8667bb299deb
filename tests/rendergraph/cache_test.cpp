// Cached passes: skipped while their key and persistent outputs are unchanged.
#include "tests/rendergraph/rg_test_util.hpp"

namespace skyglass::rg::test {
namespace {

// lut.noise (transient noise) -> lut (cached, persistent "lut") -> consumer (side effect)
void declare(RenderGraph& g, uint64_t key) {
  const ImageHandle lut = g.persistent_image(PersistentId("lut"), image2d(64, 64, VK_FORMAT_R16G16B16A16_SFLOAT));
  ImageHandle noise, lut_v1;
  add(g, "lut.noise", PassType::Compute, [&](PassBuilder& b) {
    noise = b.write(b.create_image("noise", image2d(64, 64, VK_FORMAT_R8_UNORM)), Access::StorageImageWrite);
  });
  add(g, "lut", PassType::Compute, [&](PassBuilder& b) {
    b.read(noise, Access::Sampled);
    lut_v1 = b.write(lut, Access::StorageImageWrite);
    b.set_cache_key(PersistentId("lut"), key);
  });
  add(g, "consumer", PassType::Graphics, [&](PassBuilder& b) {
    b.read(lut_v1, Access::Sampled);
    b.set_side_effect();
  });
}

/// The context the executor would hand the next frame after running `c`.
CompileContext next_frame(const RenderGraph& g, const CompiledGraph& c, bool valid = true) {
  CompileContext ctx;
  for (const PassNode& p : g.passes())
    if (p.cached()) ctx.last_cache_keys[*p.cache_id] = p.cache_key;
  for (const CompiledResource& r : c.resources)
    if (g.resources()[r.resource].lifetime == Lifetime::Persistent)
      ctx.persistent[*g.resources()[r.resource].persistent_id] = {r.final_state, valid};
  return ctx;
}

TEST(RgCache, FirstFrameRunsTheCachedPassAndItsInputs) {
  RenderGraph g;
  declare(g, 1);
  const CompiledGraph c = compile_ok(g);
  EXPECT_EQ(order_names(g, c), (std::vector<std::string>{"lut.noise", "lut", "consumer"}));
  EXPECT_TRUE(c.skipped_cached.empty());
  EXPECT_TRUE(c.culled.empty());
}

TEST(RgCache, SkippedWhenKeySameAndContentsValid) {
  RenderGraph first;
  declare(first, 1);
  const CompileContext ctx = next_frame(first, compile_ok(first));

  RenderGraph g;
  declare(g, 1);
  const CompiledGraph c = compile_ok(g, ctx);
  EXPECT_EQ(order_names(g, c), (std::vector<std::string>{"consumer"}));
  EXPECT_EQ(names_of(g, c.skipped_cached), (std::vector<std::string>{"lut"}));
  // The noise pass only fed the skipped pass: it has nothing to feed.
  EXPECT_EQ(names_of(g, c.culled), (std::vector<std::string>{"lut.noise"}));
  EXPECT_FALSE(res(g, c, "noise").used);
  // The LUT is already in the consumer's read layout: no barrier, no error.
  EXPECT_TRUE(find_pass(g, c, "consumer")->barriers.empty());
  EXPECT_TRUE(res(g, c, "lut").used);
  EXPECT_EQ(res(g, c, "lut").final_state, ctx.persistent.at(PersistentId("lut")).state);
  // Creation flags stay stable while the writer is skipped.
  EXPECT_EQ(res(g, c, "lut").image_usage,
            static_cast<VkImageUsageFlags>(VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT));
}

TEST(RgCache, RunsWhenTheKeyChanges) {
  RenderGraph first;
  declare(first, 1);
  const CompileContext ctx = next_frame(first, compile_ok(first));
  RenderGraph g;
  declare(g, 2);
  const CompiledGraph c = compile_ok(g, ctx);
  EXPECT_EQ(order_names(g, c), (std::vector<std::string>{"lut.noise", "lut", "consumer"}));
  EXPECT_TRUE(c.skipped_cached.empty());
  // Rewriting a LUT last left in SHADER_READ_ONLY: wait for its fragment readers.
  const auto b = barrier(g, c, "lut", "lut");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->src.stages, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT);
  EXPECT_EQ(b->src.access, VK_ACCESS_2_NONE);
  EXPECT_EQ(b->src.layout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  EXPECT_EQ(b->dst.layout, VK_IMAGE_LAYOUT_GENERAL);
}

TEST(RgCache, RunsWhenContentsAreInvalid) {
  RenderGraph first;
  declare(first, 1);
  const CompileContext ctx = next_frame(first, compile_ok(first), /*valid=*/false);
  RenderGraph g;
  declare(g, 1);
  const CompiledGraph c = compile_ok(g, ctx);
  EXPECT_EQ(order_names(g, c), (std::vector<std::string>{"lut.noise", "lut", "consumer"}));
  // Invalid contents start from UNDEFINED, whatever state the context remembers.
  const auto b = barrier(g, c, "lut", "lut");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->src, ResourceState{});
}

TEST(RgCache, RunsWhenThePersistentOutputIsUnknown) {
  CompileContext ctx;
  ctx.last_cache_keys[PersistentId("lut")] = 1;  // key known, but no record of the LUT's memory
  RenderGraph g;
  declare(g, 1);
  const CompiledGraph c = compile_ok(g, ctx);
  EXPECT_EQ(order_names(g, c), (std::vector<std::string>{"lut.noise", "lut", "consumer"}));
}

// lut.a -> lut.b (both cached) -> consumer
void declare_two(RenderGraph& g, uint64_t key_a, uint64_t key_b) {
  const ImageHandle a = g.persistent_image(PersistentId("a"), image2d(8, 8, VK_FORMAT_R16G16B16A16_SFLOAT));
  const ImageHandle b = g.persistent_image(PersistentId("b"), image2d(8, 8, VK_FORMAT_R16G16B16A16_SFLOAT));
  ImageHandle a1, b1;
  add(g, "lut.a", PassType::Compute, [&](PassBuilder& pb) {
    a1 = pb.write(a, Access::StorageImageWrite);
    pb.set_cache_key(PersistentId("lut.a"), key_a);
  });
  add(g, "lut.b", PassType::Compute, [&](PassBuilder& pb) {
    pb.read(a1, Access::Sampled);
    b1 = pb.write(b, Access::StorageImageWrite);
    pb.set_cache_key(PersistentId("lut.b"), key_b);
  });
  add(g, "consumer", PassType::Graphics, [&](PassBuilder& pb) {
    pb.read(b1, Access::Sampled);
    pb.set_side_effect();
  });
}

TEST(RgCache, RerunningAnUpstreamCachedPassRerunsItsCachedConsumers) {
  RenderGraph first;
  declare_two(first, 1, 1);
  const CompileContext ctx = next_frame(first, compile_ok(first));
  {
    RenderGraph g;
    declare_two(g, 1, 1);
    const CompiledGraph c = compile_ok(g, ctx);
    EXPECT_EQ(order_names(g, c), (std::vector<std::string>{"consumer"}));
    EXPECT_EQ(names_of(g, c.skipped_cached), (std::vector<std::string>{"lut.a", "lut.b"}));
  }
  {
    RenderGraph g;
    declare_two(g, 2, 1);  // only lut.a's parameters changed
    const CompiledGraph c = compile_ok(g, ctx);
    EXPECT_EQ(order_names(g, c), (std::vector<std::string>{"lut.a", "lut.b", "consumer"}));
    EXPECT_TRUE(c.skipped_cached.empty());
  }
  {
    RenderGraph g;
    declare_two(g, 1, 2);  // only lut.b's: lut.a stays skipped, lut.b reads its old output
    const CompiledGraph c = compile_ok(g, ctx);
    EXPECT_EQ(order_names(g, c), (std::vector<std::string>{"lut.b", "consumer"}));
    EXPECT_EQ(names_of(g, c.skipped_cached), (std::vector<std::string>{"lut.a"}));
    EXPECT_FALSE(barrier(g, c, "lut.b", "a"));  // a is already SHADER_READ_ONLY, read in compute before
  }
}

// Across frames a cached pass is found by its cache id, not by its label: a
// context that knows the pass's name but not its id does not skip it.
TEST(RgCache, TheCacheIdNotThePassNameCarriesTheKeyAcrossFrames) {
  const auto declare_bake = [](RenderGraph& g) {
    const ImageHandle lut =
        g.persistent_image(PersistentId("tables.lut"), image2d(8, 8, VK_FORMAT_R16G16B16A16_SFLOAT));
    ImageHandle lut_v1;
    add(g, "bake", PassType::Compute, [&](PassBuilder& b) {
      lut_v1 = b.write(lut, Access::StorageImageWrite);
      b.set_cache_key(PersistentId("tables.bake"), 5);
    });
    add(g, "consumer", PassType::Graphics, [&](PassBuilder& b) {
      b.read(lut_v1, Access::Sampled);
      b.set_side_effect();
    });
  };
  RenderGraph first;
  declare_bake(first);
  const CompiledGraph c1 = compile_ok(first);
  const ResourceState left = res(first, c1, "tables.lut").final_state;

  CompileContext by_label;
  by_label.last_cache_keys[PersistentId("bake")] = 5;
  by_label.persistent[PersistentId("tables.lut")] = {left, true};
  RenderGraph g1;
  declare_bake(g1);
  EXPECT_EQ(order_names(g1, compile_ok(g1, by_label)), (std::vector<std::string>{"bake", "consumer"}));

  CompileContext by_id = next_frame(first, c1);
  EXPECT_EQ(by_id.last_cache_keys.count(PersistentId("tables.bake")), 1u);
  RenderGraph g2;
  declare_bake(g2);
  EXPECT_EQ(order_names(g2, compile_ok(g2, by_id)), (std::vector<std::string>{"consumer"}));
}

TEST(RgCache, TwoCachedPassesMayNotShareACacheId) {
  RenderGraph g;
  const ImageHandle a = g.persistent_image(PersistentId("a"), image2d(8, 8, VK_FORMAT_R16G16B16A16_SFLOAT));
  const ImageHandle b = g.persistent_image(PersistentId("b"), image2d(8, 8, VK_FORMAT_R16G16B16A16_SFLOAT));
  add(g, "lut.a", PassType::Compute, [&](PassBuilder& pb) {
    (void)pb.write(a, Access::StorageImageWrite);
    pb.set_cache_key(PersistentId("lut"), 1);
    pb.set_side_effect();
  });
  add(g, "lut.b", PassType::Compute, [&](PassBuilder& pb) {
    (void)pb.write(b, Access::StorageImageWrite);
    pb.set_cache_key(PersistentId("lut"), 2);
    pb.set_side_effect();
  });
  ASSERT_EQ(g.declaration_errors().size(), 1u);
  EXPECT_EQ(g.declaration_errors()[0].kind, CompileErrorKind::DuplicateName);
  EXPECT_NE(g.declaration_errors()[0].message.find("cache id 'lut' is already the cache id of pass 'lut.a'"),
            std::string::npos)
      << g.declaration_errors()[0].message;
}

TEST(RgCache, APersistentIdHasAName) {
  EXPECT_THROW(PersistentId(""), std::invalid_argument);
  EXPECT_EQ(PersistentId("x").name(), "x");
  EXPECT_LT(PersistentId("a"), PersistentId("b"));
}

}  // namespace
}  // namespace skyglass::rg::test
