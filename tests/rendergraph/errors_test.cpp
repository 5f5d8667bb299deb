// Every error kind: named pass, resource and access, and the line that declared it.
#include "tests/rendergraph/rg_test_util.hpp"

namespace skyglass::rg::test {
namespace {

const ImageDesc kImg = image2d(16, 16, VK_FORMAT_R8G8B8A8_UNORM);

std::string at(uint32_t line) {
  return " (tests/rendergraph/errors_test.cpp:" + std::to_string(line) + ")";
}

/// Compiles, expects failure with exactly one error, and returns it.
CompileError single_error(const RenderGraph& g) {
  const CompileResult r = compile(g);
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.graph.has_value());
  EXPECT_EQ(r.errors.size(), 1u) << r.error_text();
  return r.errors.empty() ? CompileError{} : r.errors.front();
}

TEST(RgErrors, StaleHandleNamesTheNewerWriter) {
  RenderGraph g;
  ImageHandle v0;
  uint32_t line = 0;
  add(g, "gbuffer", PassType::Graphics, [&](PassBuilder& b) {
    v0 = b.create_image("gbuffer.albedo", kImg);
    (void)b.write(v0, Access::ColorAttachmentWrite);
    b.set_side_effect();
  });
  add(g, "lighting", PassType::Graphics, [&](PassBuilder& b) {
    line = __LINE__ + 1;
    b.read(v0, Access::Sampled);
    b.set_side_effect();
  });
  const CompileError e = single_error(g);
  EXPECT_EQ(e.kind, CompileErrorKind::StaleHandle);
  EXPECT_EQ(e.pass, "lighting");
  EXPECT_EQ(e.resource, "gbuffer.albedo");
  EXPECT_EQ(e.access, "sampled");
  EXPECT_EQ(e.where.line(), line);
  EXPECT_EQ(e.message,
            "pass 'lighting': reads image 'gbuffer.albedo' (sampled) at version 0, but 'gbuffer' "
            "already wrote version 1 — use the handle returned by write()" + at(line));
}

TEST(RgErrors, StaleWriteInTheSamePass) {
  RenderGraph g;
  uint32_t line = 0;
  add(g, "clear", PassType::Transfer, [&](PassBuilder& b) {
    const BufferHandle h = b.create_buffer("counters", BufferDesc{16});
    (void)b.write(h, Access::TransferDst);
    line = __LINE__ + 1;
    (void)b.write(h, Access::TransferDst);
    b.set_side_effect();
  });
  const CompileError e = single_error(g);
  EXPECT_EQ(e.kind, CompileErrorKind::StaleHandle);
  EXPECT_EQ(e.where.line(), line);
  EXPECT_NE(e.message.find("writes buffer 'counters' (transfer dst) at version 0, but this pass already wrote version 1"),
            std::string::npos) << e.message;
}

TEST(RgErrors, ReadBeforeWriteOfATransient) {
  RenderGraph g;
  uint32_t line = 0;
  add(g, "blur", PassType::Compute, [&](PassBuilder& b) {
    const ImageHandle h = b.create_image("blur.input", kImg);
    line = __LINE__ + 1;
    b.read(h, Access::StorageImageRead);
    b.set_side_effect();
  });
  const CompileError e = single_error(g);
  EXPECT_EQ(e.kind, CompileErrorKind::ReadBeforeWrite);
  EXPECT_EQ(e.pass, "blur");
  EXPECT_EQ(e.resource, "blur.input");
  EXPECT_EQ(e.access, "storage image read");
  EXPECT_EQ(e.where.line(), line);
  EXPECT_NE(e.message.find("pass 'blur': reads transient image 'blur.input' (storage image read) before any pass wrote it"),
            std::string::npos) << e.message;
  EXPECT_TRUE(e.message.ends_with(at(line))) << e.message;
}

TEST(RgErrors, BufferAccessOnAnImageAndImageAccessOnABuffer) {
  RenderGraph g;
  const ImageHandle img = g.import_image("env", kImg, ResourceState{});
  const BufferHandle buf = g.import_buffer("params", BufferDesc{64}, ResourceState{});
  uint32_t line1 = 0, line2 = 0;
  add(g, "sky", PassType::Graphics, [&](PassBuilder& b) {
    line1 = __LINE__ + 1;
    b.read(img, Access::UniformBuffer);
    line2 = __LINE__ + 1;
    b.read(buf, Access::Sampled);
    b.set_side_effect();
  });
  const CompileResult r = compile(g);
  ASSERT_EQ(r.errors.size(), 2u) << r.error_text();
  EXPECT_EQ(r.errors[0].kind, CompileErrorKind::IncompatibleUsage);
  EXPECT_EQ(r.errors[0].resource, "env");
  EXPECT_EQ(r.errors[0].access, "uniform buffer");
  EXPECT_EQ(r.errors[0].where.line(), line1);
  EXPECT_EQ(r.errors[0].message, "pass 'sky': uses image 'env' (uniform buffer), which is a buffer access — "
                                 "declare an access that fits an image" + at(line1));
  EXPECT_EQ(r.errors[1].kind, CompileErrorKind::IncompatibleUsage);
  EXPECT_EQ(r.errors[1].resource, "params");
  EXPECT_EQ(r.errors[1].access, "sampled");
  EXPECT_EQ(r.errors[1].where.line(), line2);
}

TEST(RgErrors, ReadOfAWritingAccessAndWriteOfAReadingAccess) {
  RenderGraph g;
  const ImageHandle img = g.import_image("target", kImg, ResourceState{});
  uint32_t line1 = 0, line2 = 0;
  add(g, "draw", PassType::Graphics, [&](PassBuilder& b) {
    line1 = __LINE__ + 1;
    b.read(img, Access::ColorAttachmentWrite);
    line2 = __LINE__ + 1;
    (void)b.write(img, Access::Sampled);
    b.set_side_effect();
  });
  const CompileResult r = compile(g);
  ASSERT_EQ(r.errors.size(), 2u) << r.error_text();
  EXPECT_EQ(r.errors[0].kind, CompileErrorKind::IncompatibleUsage);
  EXPECT_EQ(r.errors[0].where.line(), line1);
  EXPECT_NE(r.errors[0].message.find("read() of image 'target' (color attachment write), which writes"),
            std::string::npos) << r.errors[0].message;
  EXPECT_EQ(r.errors[1].where.line(), line2);
  EXPECT_NE(r.errors[1].message.find("write() of image 'target' (sampled), which only reads"),
            std::string::npos) << r.errors[1].message;
}

TEST(RgErrors, SampledAndColorAttachmentOfOneImageInOnePass) {
  RenderGraph g;
  ImageHandle v1;
  uint32_t line = 0;
  add(g, "a", PassType::Graphics, [&](PassBuilder& b) {
    v1 = b.write(b.create_image("feedback", kImg), Access::ColorAttachmentWrite);
  });
  add(g, "b", PassType::Graphics, [&](PassBuilder& b) {
    b.read(v1, Access::Sampled);
    line = __LINE__ + 1;
    (void)b.write(v1, Access::ColorAttachmentBlend);
    b.set_side_effect();
  });
  const CompileError e = single_error(g);
  EXPECT_EQ(e.kind, CompileErrorKind::IncompatibleUsage);
  EXPECT_EQ(e.pass, "b");
  EXPECT_EQ(e.resource, "feedback");
  EXPECT_EQ(e.access, "color attachment blend");
  EXPECT_EQ(e.where.line(), line);
  EXPECT_NE(e.message.find("as sampled (SHADER_READ_ONLY_OPTIMAL) and as color attachment blend (COLOR_ATTACHMENT_OPTIMAL)"),
            std::string::npos) << e.message;
}

TEST(RgErrors, DepthAccessOnAColorFormatAndShaderAccessInATransferPass) {
  RenderGraph g;
  const ImageHandle img = g.import_image("color", kImg, ResourceState{});
  uint32_t line1 = 0, line2 = 0;
  add(g, "depth", PassType::Graphics, [&](PassBuilder& b) {
    line1 = __LINE__ + 1;
    (void)b.write(img, Access::DepthAttachmentWrite);
  });
  add(g, "copy", PassType::Transfer, [&](PassBuilder& b) {
    line2 = __LINE__ + 1;
    b.read(img, Access::Sampled);
    b.set_side_effect();
  });
  const CompileResult r = compile(g);
  ASSERT_EQ(r.errors.size(), 2u) << r.error_text();
  EXPECT_EQ(r.errors[0].where.line(), line1);
  EXPECT_NE(r.errors[0].message.find("not a depth format"), std::string::npos);
  EXPECT_EQ(r.errors[1].where.line(), line2);
  EXPECT_NE(r.errors[1].message.find("from a shader in a transfer pass"), std::string::npos);
}

TEST(RgErrors, CachedPassWritingATransient) {
  RenderGraph g;
  uint32_t line = 0;
  add(g, "lut", PassType::Compute, [&](PassBuilder& b) {
    const ImageHandle h = b.create_image("lut.scratch", kImg);
    line = __LINE__ + 1;
    (void)b.write(h, Access::StorageImageWrite);
    b.set_cache_key(PersistentId("lut"), 7);
    b.set_side_effect();
  });
  const CompileError e = single_error(g);
  EXPECT_EQ(e.kind, CompileErrorKind::IncompatibleUsage);
  EXPECT_EQ(e.pass, "lut");
  EXPECT_EQ(e.resource, "lut.scratch");
  EXPECT_EQ(e.access, "storage image write");
  EXPECT_EQ(e.where.line(), line);
  EXPECT_NE(e.message.find("is cached (set_cache_key) but writes transient image 'lut.scratch'"),
            std::string::npos) << e.message;
}

TEST(RgErrors, InvalidHandle) {
  RenderGraph g;
  uint32_t line = 0;
  add(g, "post", PassType::Graphics, [&](PassBuilder& b) {
    line = __LINE__ + 1;
    b.read(ImageHandle{}, Access::Sampled);
    b.set_side_effect();
  });
  const CompileError e = single_error(g);
  EXPECT_EQ(e.kind, CompileErrorKind::InvalidHandle);
  EXPECT_EQ(e.pass, "post");
  EXPECT_EQ(e.access, "sampled");
  EXPECT_EQ(e.where.line(), line);
  EXPECT_NE(e.message.find("pass 'post': reads an invalid image handle (sampled)"), std::string::npos);
}

TEST(RgErrors, UnknownPassInRunAfter) {
  RenderGraph g;
  uint32_t line = 0;
  add(g, "ui", PassType::Graphics, [&](PassBuilder& b) {
    line = __LINE__ + 1;
    b.run_after("tonemapp");
    b.set_side_effect();
  });
  const CompileError e = single_error(g);
  EXPECT_EQ(e.kind, CompileErrorKind::UnknownPass);
  EXPECT_EQ(e.pass, "ui");
  EXPECT_EQ(e.where.line(), line);
  EXPECT_NE(e.message.find("pass 'ui': run_after('tonemapp') names no pass"), std::string::npos);
}

TEST(RgErrors, DuplicatePassAndResourceNames) {
  RenderGraph g;
  uint32_t line1 = 0, line2 = 0;
  add(g, "bloom", PassType::Compute, [&](PassBuilder& b) {
    (void)b.write(b.create_image("bloom.out", kImg), Access::StorageImageWrite);
    b.set_side_effect();
  });
  line1 = __LINE__ + 1;
  g.add_pass<NoData>("bloom", PassType::Compute,
      [&](PassBuilder& b, NoData&) {
        line2 = __LINE__ + 1;
        (void)b.write(b.create_image("bloom.out", kImg), Access::StorageImageWrite);
        b.set_side_effect();
      },
      [](const NoData&, PassContext&) {});
  const CompileResult r = compile(g);
  ASSERT_EQ(r.errors.size(), 2u) << r.error_text();
  EXPECT_EQ(r.errors[0].kind, CompileErrorKind::DuplicateName);
  EXPECT_EQ(r.errors[0].pass, "bloom");
  EXPECT_EQ(r.errors[0].where.line(), line1);
  EXPECT_NE(r.errors[0].message.find("pass 'bloom' is declared twice"), std::string::npos);
  EXPECT_EQ(r.errors[1].kind, CompileErrorKind::DuplicateName);
  EXPECT_EQ(r.errors[1].resource, "bloom.out");
  EXPECT_EQ(r.errors[1].where.line(), line2);
  EXPECT_NE(r.errors[1].message.find("resource 'bloom.out' is declared twice"), std::string::npos);
}

TEST(RgErrors, CycleThroughRunAfterNamesThePasses) {
  RenderGraph g;
  uint32_t line = 0;
  add(g, "a", PassType::Compute, [&](PassBuilder& b) {
    b.run_after("b");
    b.set_side_effect();
  });
  add(g, "b", PassType::Compute, [&](PassBuilder& b) {
    line = __LINE__ + 1;
    b.run_after("a");
    b.set_side_effect();
  });
  add(g, "c", PassType::Compute, [&](PassBuilder& b) { b.set_side_effect(); });
  const CompileError e = single_error(g);
  EXPECT_EQ(e.kind, CompileErrorKind::Cycle);
  EXPECT_EQ(e.pass, "a");
  EXPECT_EQ(e.where.line(), line);
  EXPECT_NE(e.message.find("'a' -> 'b' -> 'a'"), std::string::npos) << e.message;
}

TEST(RgErrors, RunAfterItselfIsACycle) {
  RenderGraph g;
  add(g, "loop", PassType::Compute, [&](PassBuilder& b) {
    b.run_after("loop");
    b.set_side_effect();
  });
  EXPECT_EQ(single_error(g).kind, CompileErrorKind::Cycle);
}

TEST(RgErrors, CycleThroughDataAndRunAfter) {
  RenderGraph g;
  ImageHandle v1;
  uint32_t line = 0;
  add(g, "producer", PassType::Transfer, [&](PassBuilder& b) {
    v1 = b.write(b.create_image("img", kImg), Access::TransferDst);
    line = __LINE__ + 1;
    b.run_after("consumer");
  });
  add(g, "consumer", PassType::Transfer, [&](PassBuilder& b) {
    b.read(v1, Access::TransferSrc);
    b.set_side_effect();
  });
  const CompileError e = single_error(g);
  EXPECT_EQ(e.kind, CompileErrorKind::Cycle);
  EXPECT_EQ(e.where.line(), line);  // points at the run_after() to remove
  EXPECT_NE(e.message.find("'consumer' -> 'producer' -> 'consumer'"), std::string::npos) << e.message;
}

TEST(RgErrors, ReadingAnOverwrittenVersionIsStaleEvenInTheWritingPass) {
  RenderGraph g;
  ImageHandle v1;
  add(g, "twice", PassType::Transfer, [&](PassBuilder& b) {
    v1 = b.write(b.create_image("img", kImg), Access::TransferDst);
    (void)b.write(v1, Access::TransferDst);
    b.set_side_effect();
  });
  add(g, "between", PassType::Transfer, [&](PassBuilder& b) {
    b.read(v1, Access::TransferSrc);
    b.set_side_effect();
  });
  const CompileError e = single_error(g);
  EXPECT_EQ(e.kind, CompileErrorKind::StaleHandle);
  EXPECT_NE(e.message.find("but 'twice' already wrote version 2"), std::string::npos) << e.message;
}

TEST(RgErrors, EveryProblemIsReportedAtOnce) {
  RenderGraph g;
  ImageHandle stale;
  add(g, "producer", PassType::Graphics, [&](PassBuilder& b) {
    stale = b.create_image("img", kImg);
    (void)b.write(stale, Access::ColorAttachmentWrite);
  });
  add(g, "consumer", PassType::Graphics, [&](PassBuilder& b) {
    b.read(stale, Access::Sampled);          // 1: stale handle
    b.run_after("missing");                  // 2: unknown pass
    b.set_side_effect();
  });
  add(g, "sampler", PassType::Graphics, [&](PassBuilder& b) {
    b.read(b.create_image("never.written", kImg), Access::Sampled);  // 3: read before write
    b.set_side_effect();
  });
  const CompileResult r = compile(g);
  EXPECT_FALSE(r.ok());
  ASSERT_EQ(r.errors.size(), 3u) << r.error_text();
  EXPECT_EQ(r.errors[0].kind, CompileErrorKind::StaleHandle);
  EXPECT_EQ(r.errors[1].kind, CompileErrorKind::UnknownPass);
  EXPECT_EQ(r.errors[2].kind, CompileErrorKind::ReadBeforeWrite);
  const std::string text = r.error_text();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3);
  EXPECT_NE(text.find("'consumer'"), std::string::npos);
  EXPECT_NE(text.find("'never.written'"), std::string::npos);
}

TEST(RgErrors, AFailedWriteStillReturnsAUsableHandle) {
  RenderGraph g;
  ImageHandle v0, after;
  add(g, "a", PassType::Graphics, [&](PassBuilder& b) {
    v0 = b.create_image("img", kImg);
    (void)b.write(v0, Access::ColorAttachmentWrite);
  });
  add(g, "b", PassType::Graphics, [&](PassBuilder& b) {
    after = b.write(v0, Access::ColorAttachmentBlend);  // stale: one error ...
  });
  add(g, "c", PassType::Graphics, [&](PassBuilder& b) {
    b.read(after, Access::Sampled);                    // ... and no follow-on error here
    b.set_side_effect();
  });
  EXPECT_EQ(single_error(g).kind, CompileErrorKind::StaleHandle);
}

TEST(RgErrors, ImageWithoutAFormat) {
  RenderGraph g;
  uint32_t line = 0;
  add(g, "a", PassType::Graphics, [&](PassBuilder& b) {
    line = __LINE__ + 1;
    (void)b.write(b.create_image("noformat", ImageDesc{}), Access::ColorAttachmentWrite);
    b.set_side_effect();
  });
  const CompileError e = single_error(g);
  EXPECT_EQ(e.kind, CompileErrorKind::IncompatibleUsage);
  EXPECT_EQ(e.resource, "noformat");
  EXPECT_EQ(e.where.line(), line);
}

}  // namespace
}  // namespace skyglass::rg::test
