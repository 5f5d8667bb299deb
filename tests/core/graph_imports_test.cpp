// Imports in one call (rendergraph/executor/imports.hpp): the graph resource
// takes the object's name and size and is bound to it, so the executor finds the
// object with no second registration; a graph resource imported without an
// object is refused when it would execute, with a message saying how to import it.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

#include "engine/core/buffer.hpp"
#include "rendergraph/compiled_graph.hpp"
#include "rendergraph/executor/executor.hpp"
#include "rendergraph/executor/imports.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "tests/support/vulkan_test.hpp"

using namespace skyglass;

namespace {

class GraphImportsTest : public test::VulkanTest {};

constexpr rg::ResourceState k_untouched{VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED};
constexpr rg::ResourceState k_host_read{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT,
                                        VK_IMAGE_LAYOUT_UNDEFINED};
constexpr uint32_t k_pattern = 0x5eed1234u;

// One transfer pass that fills `target` with k_pattern.
void add_fill(rg::RenderGraph& graph, rg::BufferHandle target) {
  struct Data {
    rg::BufferHandle target;
  };
  graph.add_pass<Data>(
      "fill", rg::PassType::Transfer,
      [&](rg::PassBuilder& b, Data& d) {
        d.target = b.write(target, rg::Access::TransferDst);
        b.set_side_effect();
      },
      [](const Data& d, rg::PassContext& pc) {
        vkCmdFillBuffer(pc.cmd(), pc.buffer(d.target).handle(), 0, VK_WHOLE_SIZE, k_pattern);
      });
}

rg::CompiledGraph compile_or_fail(rg::Executor& executor, const rg::RenderGraph& graph) {
  rg::CompileResult result = rg::compile(graph, executor.compile_context(graph));
  if (!result.ok()) throw std::logic_error(result.error_text());
  return std::move(*result.graph);
}

TEST_F(GraphImportsTest, TheGraphResourceIsNamedDescribedAndBoundByTheObject) {
  core::Buffer target(ctx(), 64, VK_BUFFER_USAGE_TRANSFER_DST_BIT, core::MemoryUsage::Readback, "probe.target");
  std::memset(target.mapped(), 0, 64);
  rg::Executor executor(ctx());
  rg::RenderGraph graph;
  const rg::BufferHandle h = rg::import_buffer(graph, target, k_untouched, k_host_read);
  const rg::ResourceNode& node = graph.resources()[h.index];
  EXPECT_EQ(node.name, "probe.target");
  EXPECT_EQ(node.buffer.size, 64u);
  EXPECT_EQ(rg::imported_buffer(node), &target);
  EXPECT_EQ(rg::imported_image(node), nullptr);
  add_fill(graph, h);
  executor.execute(graph, compile_or_fail(executor, graph));
  uint32_t word = 0;
  std::memcpy(&word, static_cast<const std::byte*>(target.mapped()) + 60, sizeof word);
  EXPECT_EQ(word, k_pattern);
}

TEST_F(GraphImportsTest, AnImportWithoutAnObjectIsRefusedNamingIt) {
  rg::Executor executor(ctx());
  rg::RenderGraph graph;
  const rg::BufferHandle h = graph.import_buffer("declared.only", rg::BufferDesc{64}, k_untouched, k_host_read);
  add_fill(graph, h);
  const rg::CompiledGraph compiled = compile_or_fail(executor, graph);
  try {
    executor.execute(graph, compiled);
    FAIL() << "an import with no object executed";
  } catch (const std::logic_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'declared.only'"), std::string::npos) << message;
    EXPECT_NE(message.find("rg::import_buffer"), std::string::npos) << message;
  }
}

TEST_F(GraphImportsTest, OnlyImportsCanBeBound) {
  rg::RenderGraph graph;
  const rg::BufferHandle persistent = graph.persistent_buffer(rg::PersistentId("table"), rg::BufferDesc{64});
  EXPECT_THROW(graph.bind_import(persistent.index, this), std::logic_error);
  EXPECT_THROW(graph.bind_import(7, this), std::logic_error);
}

}  // namespace
