// Scheduling: execution order follows the data, ties break by pass name.
#include "tests/rendergraph/rg_test_util.hpp"

namespace skyglass::rg::test {
namespace {

const ImageDesc kImg = image2d(16, 16, VK_FORMAT_R8G8B8A8_UNORM);

TEST(RgSchedule, ChainRunsInDataOrderNotNameOrder) {
  RenderGraph g;
  ImageHandle a, b;
  add(g, "z.first", PassType::Graphics, [&](PassBuilder& pb) {
    a = pb.write(pb.create_image("a", kImg), Access::ColorAttachmentWrite);
  });
  add(g, "m.second", PassType::Graphics, [&](PassBuilder& pb) {
    pb.read(a, Access::Sampled);
    b = pb.write(pb.create_image("b", kImg), Access::ColorAttachmentWrite);
  });
  add(g, "a.third", PassType::Graphics, [&](PassBuilder& pb) {
    pb.read(b, Access::Sampled);
    pb.set_side_effect();
  });
  const CompiledGraph c = compile_ok(g);
  EXPECT_EQ(order_names(g, c), (std::vector<std::string>{"z.first", "m.second", "a.third"}));
}

TEST(RgSchedule, DiamondOrdersBranchesByName) {
  RenderGraph g;
  ImageHandle top, left, right;
  add(g, "top", PassType::Graphics, [&](PassBuilder& b) {
    top = b.write(b.create_image("top", kImg), Access::ColorAttachmentWrite);
  });
  add(g, "right", PassType::Graphics, [&](PassBuilder& b) {
    b.read(top, Access::Sampled);
    right = b.write(b.create_image("right", kImg), Access::ColorAttachmentWrite);
  });
  add(g, "left", PassType::Graphics, [&](PassBuilder& b) {
    b.read(top, Access::Sampled);
    left = b.write(b.create_image("left", kImg), Access::ColorAttachmentWrite);
  });
  add(g, "bottom", PassType::Graphics, [&](PassBuilder& b) {
    b.read(left, Access::Sampled);
    b.read(right, Access::Sampled);
    b.set_side_effect();
  });
  const CompiledGraph c = compile_ok(g);
  EXPECT_EQ(order_names(g, c), (std::vector<std::string>{"top", "left", "right", "bottom"}));
}

TEST(RgSchedule, IndependentPassesRunInNameOrderWhateverTheDeclarationOrder) {
  for (const bool reversed : {false, true}) {
    RenderGraph g;
    const std::vector<std::string> names = reversed ? std::vector<std::string>{"c", "b", "a"}
                                                    : std::vector<std::string>{"a", "b", "c"};
    for (const std::string& n : names) add(g, n, PassType::Compute, [&](PassBuilder& b) { b.set_side_effect(); });
    const CompiledGraph c = compile_ok(g);
    EXPECT_EQ(order_names(g, c), (std::vector<std::string>{"a", "b", "c"})) << reversed;
  }
}

TEST(RgSchedule, WriteAfterReadRunsTheReaderFirst) {
  RenderGraph g;
  ImageHandle v1, v2;
  add(g, "a.clear", PassType::Transfer, [&](PassBuilder& b) {
    v1 = b.write(b.create_image("target", kImg), Access::TransferDst);
  });
  // By name "z.reader" would run after "c.blend"; the write-after-read edge forbids it.
  add(g, "z.reader", PassType::Graphics, [&](PassBuilder& b) {
    b.read(v1, Access::Sampled);
    b.set_side_effect();
  });
  add(g, "c.blend", PassType::Graphics, [&](PassBuilder& b) {
    v2 = b.write(v1, Access::ColorAttachmentBlend);
  });
  add(g, "d.present", PassType::Graphics, [&](PassBuilder& b) {
    b.read(v2, Access::Sampled);
    b.set_side_effect();
  });
  const CompiledGraph c = compile_ok(g);
  EXPECT_EQ(order_names(g, c), (std::vector<std::string>{"a.clear", "z.reader", "c.blend", "d.present"}));
}

TEST(RgSchedule, RunAfterOrdersAndKeepsItsTarget) {
  RenderGraph g;
  add(g, "a", PassType::Compute, [&](PassBuilder& b) {
    b.set_side_effect();
    b.run_after("b.helper");
  });
  // Nothing reads what b.helper writes; the run_after edge alone keeps it.
  add(g, "b.helper", PassType::Graphics, [&](PassBuilder& b) {
    (void)b.write(b.create_image("scratch", kImg), Access::ColorAttachmentWrite);
  });
  const CompiledGraph c = compile_ok(g);
  EXPECT_EQ(order_names(g, c), (std::vector<std::string>{"b.helper", "a"}));
  EXPECT_TRUE(c.culled.empty());
}

TEST(RgSchedule, ReadersOfOneVersionAreUnorderedAmongThemselves) {
  RenderGraph g;
  ImageHandle v;
  add(g, "producer", PassType::Graphics, [&](PassBuilder& b) {
    v = b.write(b.create_image("img", kImg), Access::ColorAttachmentWrite);
  });
  for (const char* name : {"reader.2", "reader.1", "reader.3"})
    add(g, name, PassType::Graphics, [&](PassBuilder& b) {
      b.read(v, Access::Sampled);
      b.set_side_effect();
    });
  const CompiledGraph c = compile_ok(g);
  EXPECT_EQ(order_names(g, c),
            (std::vector<std::string>{"producer", "reader.1", "reader.2", "reader.3"}));
}

}  // namespace
}  // namespace skyglass::rg::test
