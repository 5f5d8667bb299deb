// A frame-like graph (declared in rg_test_util.cpp) small enough to derive its
// order, barriers and lifetimes by hand: golden compiler output, invariance to
// declaration order, and the Graphviz dump. It is not the engine's frame, and
// need not follow it: the engine's real frame graphs, every mode, are composed
// and compiled on the CPU in tests/renderer/frame_graph_test.cpp.
//
//   atmosphere.transmittance (cached, compute) -> persistent atmosphere.transmittance
//   atmosphere.scattering    (cached, compute) -> persistent atmosphere.scattering
//   gbuffer   -> gbuffer.depth (D32), .albedo, .normal, .material
//   lighting  samples the G-buffer and both LUTs -> hdr
//   tonemap   samples hdr -> ldr
//   readback  copies hdr and ldr into the imported output.readback (side effect)
//   debug.overlay samples hdr -> debug.overlay; nothing consumes it: culled
#include "tests/rendergraph/rg_test_util.hpp"

#include <cstdlib>
#include <fstream>
#include <set>

namespace skyglass::rg::test {
namespace {

constexpr VkPipelineStageFlags2 kColorOut = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
constexpr VkPipelineStageFlags2 kFragment = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
constexpr VkPipelineStageFlags2 kCompute = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkPipelineStageFlags2 kTransfer = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
constexpr VkPipelineStageFlags2 kTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkAccessFlags2 kSampled = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;

const ResourceState kUndefined{};
const ResourceState kColorWritten{kColorOut, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
const ResourceState kSampledInFragment{kFragment, kSampled, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
const ResourceState kStorageWritten{kCompute, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL};
const ResourceState kCopySource{kTransfer, VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL};

struct Expected {
  std::string resource;
  ResourceState src, dst;
  std::string alias_previous = {};  ///< non-empty: an alias handoff from that resource
};

void expect_barriers(const RenderGraph& g, const CompiledGraph& c, std::string_view pass,
                     const std::vector<Expected>& expected) {
  SCOPED_TRACE(std::string(pass));
  const CompiledPass* p = find_pass(g, c, pass);
  ASSERT_NE(p, nullptr);
  ASSERT_EQ(p->barriers.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    const Barrier& b = p->barriers[i];
    EXPECT_EQ(g.resources()[b.resource].name, expected[i].resource) << i;
    EXPECT_EQ(b.src, expected[i].src) << expected[i].resource;
    EXPECT_EQ(b.dst, expected[i].dst) << expected[i].resource;
    EXPECT_EQ(b.alias_handoff, !expected[i].alias_previous.empty()) << expected[i].resource;
    if (b.alias_handoff) {
      EXPECT_EQ(g.resources()[b.alias_previous].name, expected[i].alias_previous);
    }
  }
}

CompileContext second_frame_context(const RenderGraph& g, const CompiledGraph& c) {
  CompileContext ctx;
  ctx.last_cache_keys[PersistentId("atmosphere.transmittance")] = k_transmittance_key;
  ctx.last_cache_keys[PersistentId("atmosphere.scattering")] = k_scattering_key;
  for (const char* name : {"atmosphere.transmittance", "atmosphere.scattering"})
    ctx.persistent[PersistentId(name)] = {res(g, c, name).final_state, true};
  return ctx;
}

TEST(RgFrame, GoldenOrderCullingAndLifetimes) {
  RenderGraph g;
  declare_frame_like_graph(g, 0);
  const CompiledGraph c = compile_ok(g);
  EXPECT_EQ(order_names(g, c),
            (std::vector<std::string>{"atmosphere.transmittance", "atmosphere.scattering", "gbuffer",
                                      "lighting", "tonemap", "readback"}));
  EXPECT_EQ(names_of(g, c.culled), (std::vector<std::string>{"debug.overlay"}));
  EXPECT_TRUE(c.skipped_cached.empty());
  EXPECT_FALSE(res(g, c, "debug.overlay").used);
  const std::vector<std::tuple<std::string, uint32_t, uint32_t>> lifetimes = {
      {"atmosphere.transmittance", 0, 3}, {"atmosphere.scattering", 1, 3}, {"gbuffer.depth", 2, 3},
      {"gbuffer.albedo", 2, 3}, {"gbuffer.normal", 2, 3}, {"gbuffer.material", 2, 3},
      {"hdr", 3, 5}, {"ldr", 4, 5}, {"output.readback", 5, 5}};
  for (const auto& [name, first, last] : lifetimes) {
    EXPECT_TRUE(res(g, c, name).used) << name;
    EXPECT_EQ(res(g, c, name).first_use, first) << name;
    EXPECT_EQ(res(g, c, name).last_use, last) << name;
  }
  // ldr [4..5] starts after the G-buffer [2..3] died: it takes over the first
  // G-buffer target by name (greedy by first use, ties by name). hdr [3..5]
  // overlaps them all.
  ASSERT_EQ(c.alias_groups.size(), 1u);
  EXPECT_EQ(c.alias_groups[0].resources,
            (std::vector<uint32_t>{g.find_resource("gbuffer.albedo"), g.find_resource("ldr")}));
  EXPECT_EQ(c.alias_groups[0].size_estimate, 640u * 480u * 4u);
  EXPECT_EQ(res(g, c, "hdr").alias_group, -1);
  EXPECT_EQ(res(g, c, "gbuffer.depth").alias_group, -1);
  EXPECT_EQ(res(g, c, "hdr").image_usage,
            static_cast<VkImageUsageFlags>(VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
                                           VK_IMAGE_USAGE_TRANSFER_SRC_BIT));
  EXPECT_EQ(res(g, c, "output.readback").buffer_usage,
            static_cast<VkBufferUsageFlags>(VK_BUFFER_USAGE_TRANSFER_DST_BIT));
}

TEST(RgFrame, GoldenBarriers) {
  RenderGraph g;
  declare_frame_like_graph(g, 0);
  const CompiledGraph c = compile_ok(g);
  expect_barriers(g, c, "atmosphere.transmittance", {{"atmosphere.transmittance", kUndefined, kStorageWritten}});
  expect_barriers(g, c, "atmosphere.scattering",
                  {{"atmosphere.transmittance", kStorageWritten,
                    {kCompute, kSampled, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}},
                   {"atmosphere.scattering", kUndefined, kStorageWritten}});
  expect_barriers(g, c, "gbuffer",
                  {{"gbuffer.depth", kUndefined,
                    {kTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                     VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL}},
                   {"gbuffer.albedo", kUndefined, kColorWritten},
                   {"gbuffer.normal", kUndefined, kColorWritten},
                   {"gbuffer.material", kUndefined, kColorWritten}});
  expect_barriers(g, c, "lighting",
                  {{"gbuffer.albedo", kColorWritten, kSampledInFragment},
                   {"gbuffer.normal", kColorWritten, kSampledInFragment},
                   {"gbuffer.material", kColorWritten, kSampledInFragment},
                   {"gbuffer.depth",
                    {kTests, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL},
                    {kFragment, kSampled, VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL}},
                   // Already SHADER_READ_ONLY for scattering's compute read; fragment needs its own dependency.
                   {"atmosphere.transmittance",
                    {kCompute, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}, kSampledInFragment},
                   {"atmosphere.scattering", kStorageWritten, kSampledInFragment},
                   {"hdr", kUndefined, kColorWritten}});
  // ldr reuses gbuffer.albedo's memory: wait for lighting's fragment reads of it.
  expect_barriers(g, c, "tonemap",
                  {{"hdr", kColorWritten, kSampledInFragment},
                   {"ldr", {kFragment, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED}, kColorWritten,
                    "gbuffer.albedo"}});
  expect_barriers(g, c, "readback",
                  {{"hdr", {kFragment, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}, kCopySource},
                   {"ldr", kColorWritten, kCopySource},
                   {"output.readback", {VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED},
                    {kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED}}});
  ASSERT_EQ(c.final_barriers.size(), 1u);
  EXPECT_EQ(c.final_barriers[0].kind, ResourceKind::Buffer);
  EXPECT_EQ(c.final_barriers[0].resource, g.find_resource("output.readback"));
  EXPECT_EQ(c.final_barriers[0].src,
            (ResourceState{kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_UNDEFINED}));
  EXPECT_EQ(c.final_barriers[0].dst, k_host_read);
  // What the executor stores for next frame.
  EXPECT_EQ(res(g, c, "atmosphere.transmittance").final_state,
            (ResourceState{kCompute | kFragment, kSampled, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}));
  EXPECT_EQ(res(g, c, "atmosphere.scattering").final_state, kSampledInFragment);
}

TEST(RgFrame, SecondFrameSkipsTheUnchangedAtmosphere) {
  RenderGraph first;
  declare_frame_like_graph(first, 0);
  const CompileContext ctx = second_frame_context(first, compile_ok(first));
  RenderGraph g;
  declare_frame_like_graph(g, 0);
  const CompiledGraph c = compile_ok(g, ctx);
  EXPECT_EQ(order_names(g, c), (std::vector<std::string>{"gbuffer", "lighting", "tonemap", "readback"}));
  EXPECT_EQ(names_of(g, c.skipped_cached),
            (std::vector<std::string>{"atmosphere.transmittance", "atmosphere.scattering"}));
  EXPECT_EQ(names_of(g, c.culled), (std::vector<std::string>{"debug.overlay"}));
  // The LUTs are already readable by the fragment shader: no barriers for them.
  EXPECT_FALSE(barrier(g, c, "lighting", "atmosphere.transmittance"));
  EXPECT_FALSE(barrier(g, c, "lighting", "atmosphere.scattering"));
  EXPECT_EQ(find_pass(g, c, "lighting")->barriers.size(), 5u);  // 4 G-buffer targets + hdr
  EXPECT_EQ(res(g, c, "atmosphere.scattering").final_state,
            ctx.persistent.at(PersistentId("atmosphere.scattering")).state);
  EXPECT_EQ(res(g, c, "atmosphere.transmittance").first_use, 1u);
}

TEST(RgFrame, CompiledGraphIsInvariantToDeclarationOrder) {
  RenderGraph reference;
  declare_frame_like_graph(reference, 0);
  const CompiledGraph ref = compile_ok(reference);
  const std::string expected = canonical(reference, ref);
  const std::string expected_dot = ref.to_dot(reference);
  RenderGraph ref2;
  declare_frame_like_graph(ref2, 0);
  const CompileContext ctx = second_frame_context(reference, ref);
  const std::string expected_second = canonical(ref2, compile_ok(ref2, ctx));

  std::set<std::vector<std::string>> declaration_orders;
  for (unsigned seed = 1; seed <= 60; ++seed) {
    RenderGraph g;
    declare_frame_like_graph(g, seed);
    std::vector<std::string> declared;
    for (const PassNode& p : g.passes()) declared.push_back(p.name);
    for (const ResourceNode& r : g.resources()) declared.push_back(r.name);
    declaration_orders.insert(declared);
    const CompiledGraph c = compile_ok(g);
    EXPECT_EQ(canonical(g, c), expected) << "seed " << seed;
    EXPECT_EQ(c.to_dot(g), expected_dot) << "seed " << seed;
    RenderGraph g2;
    declare_frame_like_graph(g2, seed);
    EXPECT_EQ(canonical(g2, compile_ok(g2, ctx)), expected_second) << "seed " << seed;
  }
  EXPECT_GT(declaration_orders.size(), 20u);  // the seeds really did shuffle the declarations
}

TEST(RgFrame, DotDumpShowsPassesResourcesAndCulling) {
  RenderGraph g;
  declare_frame_like_graph(g, 0);
  const CompiledGraph c = compile_ok(g);
  const std::string dot = c.to_dot(g);
  EXPECT_EQ(dot.rfind("digraph rendergraph {", 0), 0u);
  EXPECT_NE(dot.find("\"pass:lighting\" [shape=box, label=\"3: lighting\"]"), std::string::npos) << dot;
  EXPECT_NE(dot.find("\"pass:debug.overlay\" [shape=box, style=dashed"), std::string::npos) << dot;
  EXPECT_NE(dot.find("\"res:gbuffer.albedo\" [shape=ellipse, label=\"gbuffer.albedo\\ntransient [2..3]"),
            std::string::npos) << dot;
  EXPECT_NE(dot.find("\"res:debug.overlay\" [shape=ellipse, style=dashed"), std::string::npos) << dot;
  EXPECT_NE(dot.find("\"pass:gbuffer\" -> \"res:gbuffer.albedo\""), std::string::npos) << dot;
  EXPECT_NE(dot.find("\"res:hdr\" -> \"pass:tonemap\""), std::string::npos) << dot;
  EXPECT_EQ(dot, c.to_dot(g));  // deterministic

  RenderGraph g2;
  declare_frame_like_graph(g2, 0);
  const CompiledGraph c2 = compile_ok(g2, second_frame_context(g, c));
  EXPECT_NE(c2.to_dot(g2).find("\"pass:atmosphere.scattering\" [shape=box, style=dotted"), std::string::npos);
}

TEST(RgFrame, DotDumpIsAcceptedByGraphviz) {
#ifndef SKYGLASS_DOT_EXECUTABLE
  GTEST_SKIP() << "Graphviz dot not found at configure time";
#else
  RenderGraph g;
  declare_frame_like_graph(g, 0);
  // Quotes and backslashes in names must be escaped.
  add(g, "say \"hi\" \\", PassType::Compute, [&](PassBuilder& b) {
    (void)b.write(b.create_image("odd \"name\"", image2d(4, 4, VK_FORMAT_R8_UNORM)), Access::StorageImageWrite);
  });
  const CompiledGraph c = compile_ok(g);
  const std::string dir = ::testing::TempDir();
  const std::string in = dir + "rg_frame.dot", out = dir + "rg_frame.svg";
  std::ofstream(in) << c.to_dot(g);
  const std::string cmd = std::string(SKYGLASS_DOT_EXECUTABLE) + " -Tsvg -o '" + out + "' '" + in + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream svg(out);
  const std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("lighting"), std::string::npos);
#endif
}

}  // namespace
}  // namespace skyglass::rg::test
