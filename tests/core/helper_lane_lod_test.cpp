// The minimal reproducer of the texture level-of-detail defect along triangle
// edges (docs/raster-fidelity.md). One quad of two triangles samples a texture
// whose mip levels hold distinct solid values with implicit derivatives, and
// writes the level it read, so every pixel's chosen level is known exactly.
// The UV is the varying times a scale of 1.0 that comes from nowhere, a push
// constant, a uniform buffer or a storage buffer (mip_level_probe.frag).
//
// - Varyings, push constants and uniform buffers: every pixel reads the level
//   its footprint calls for, edge pixels included. These are the sources the
//   engine's material path uses for texture coordinates (common/material_uv.glsl).
// - Storage buffers: on Mesa llvmpipe 22.3 a storage-buffer load returns 0 in
//   helper lanes, so the helpers' UV is (0, 0), the quad's derivative is the UV
//   itself and the pixels of every quad a triangle edge crosses read a level far
//   too coarse. The test asserts that signature where the defect is documented
//   (llvmpipe, Mesa 22.x) and reports the count elsewhere.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/barriers.hpp"
#include "engine/core/buffer.hpp"
#include "engine/core/descriptors.hpp"
#include "engine/core/driver_quirks.hpp"
#include "engine/core/image.hpp"
#include "engine/core/pipeline.hpp"
#include "engine/core/sampler.hpp"
#include "engine/core/transfer.hpp"
#include "tests/support/vulkan_test.hpp"

#include <glm/glm.hpp>

using namespace skyglass;

namespace {

constexpr uint32_t k_size = 128;     // render target, pixels
constexpr uint32_t k_texture = 256;  // probe texture, texels (9 levels)
constexpr uint32_t k_levels = 9;

enum class Source : uint32_t { None = 0, StorageBuffer = 1, PushConstant = 2, UniformBuffer = 3 };

const char* name(Source s) {
  switch (s) {
    case Source::None:
      return "varying";
    case Source::StorageBuffer:
      return "storage buffer";
    case Source::PushConstant:
      return "push constant";
    case Source::UniformBuffer:
      return "uniform buffer";
  }
  return "?";
}

struct Push {
  glm::vec4 clip[4];
  glm::vec4 uv[2];
  glm::vec4 scale{1.0f};
};

/// A quad in pixel coordinates with a clip w per corner (w != 1: perspective).
struct Quad {
  glm::vec2 pixel[4];
  float w[4];
  glm::vec2 uv[4];
};

Push push_of(const Quad& q) {
  Push p;
  for (int i = 0; i < 4; ++i) {
    const glm::vec2 ndc = q.pixel[i] / float(k_size) * 2.0f - 1.0f;
    p.clip[i] = glm::vec4(ndc * q.w[i], 0.5f * q.w[i], q.w[i]);
  }
  p.uv[0] = glm::vec4(q.uv[0], q.uv[1]);
  p.uv[1] = glm::vec4(q.uv[2], q.uv[3]);
  return p;
}

/// Perspective-correct UV at a pixel-space point, or nothing outside the quad.
std::optional<glm::vec2> uv_at(const Quad& q, glm::vec2 p) {
  static constexpr int tris[2][3] = {{0, 1, 2}, {0, 2, 3}};
  for (const auto& t : tris) {
    const glm::vec2 a = q.pixel[t[0]], b = q.pixel[t[1]], c = q.pixel[t[2]];
    const auto cross = [](glm::vec2 u, glm::vec2 v) { return u.x * v.y - u.y * v.x; };
    const float area = cross(b - a, c - a);
    const float l1 = cross(p - a, c - a) / area, l2 = cross(b - a, p - a) / area, l0 = 1.0f - l1 - l2;
    if (l0 < 0.0f || l1 < 0.0f || l2 < 0.0f) continue;
    const float p0 = l0 / q.w[t[0]], p1 = l1 / q.w[t[1]], p2 = l2 / q.w[t[2]], s = p0 + p1 + p2;
    return (p0 * q.uv[t[0]] + p1 * q.uv[t[1]] + p2 * q.uv[t[2]]) / s;
  }
  return std::nullopt;
}

/// The level of detail the footprint calls for at a pixel centre: log2 of the
/// longer of the two one-pixel UV steps, in texels (Vulkan spec, "Scale Factor").
std::optional<double> footprint_lod(const Quad& q, int x, int y) {
  const glm::vec2 c(float(x) + 0.5f, float(y) + 0.5f);
  const auto u = uv_at(q, c), ux = uv_at(q, c + glm::vec2(1, 0)), uy = uv_at(q, c + glm::vec2(0, 1));
  const auto uxm = uv_at(q, c - glm::vec2(1, 0)), uym = uv_at(q, c - glm::vec2(0, 1));
  if (!u) return std::nullopt;
  // One-sided steps at the quad's own border (its derivatives extrapolate the plane).
  const glm::vec2 dx = ux ? *ux - *u : (uxm ? *u - *uxm : glm::vec2(0));
  const glm::vec2 dy = uy ? *uy - *u : (uym ? *u - *uym : glm::vec2(0));
  const double rho = std::max(glm::length(dx), glm::length(dy)) * double(k_texture);
  return std::log2(rho);
}

struct Probe {
  std::vector<float> level;  // per pixel; -1 where the quad is absent
};

void transition(VkCommandBuffer cmd, const VkImageMemoryBarrier2& b) {
  core::barrier(cmd, std::span(&b, 1));
}

class HelperLaneLodTest : public test::VulkanTest {
 protected:
  Probe render(const Quad& quad, Source source) {
    core::Context& c = ctx();
    core::PipelineLayout layout(c, "mip_level_probe",
                                {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT},
                                 {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT},
                                 {2, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_FRAGMENT_BIT}},
                                sizeof(Push), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT);
    core::GraphicsPipelineDesc desc;
    desc.name = std::string("mip_level_probe.") + name(source);
    desc.vertex_shader = "mip_level_probe.vert";
    desc.fragment_shader = "mip_level_probe.frag";
    desc.color_formats = {VK_FORMAT_R32_SFLOAT};
    desc.fragment_constants = {static_cast<uint32_t>(source)};
    core::Pipeline pipeline(c, layout, desc);

    // Level L of the texture holds 16 L / 255 (exact in UNORM8): written by clears, no blits.
    core::Image levels(c, {.width = k_texture,
                           .height = k_texture,
                           .mip_levels = k_levels,
                           .format = VK_FORMAT_R8G8B8A8_UNORM,
                           .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                           .name = "mip_level_probe.levels"});
    core::Image target(c, {.width = k_size,
                           .height = k_size,
                           .format = VK_FORMAT_R32_SFLOAT,
                           .usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                           .name = "mip_level_probe.target"});
    // Nearest texel of the nearest level: the value read names one level.
    core::Sampler sampler(c, VK_FILTER_NEAREST, VK_FILTER_NEAREST, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                          VK_SAMPLER_ADDRESS_MODE_REPEAT, VK_SAMPLER_ADDRESS_MODE_REPEAT,
                          VK_SAMPLER_ADDRESS_MODE_REPEAT);
    const glm::vec4 one(1.0f);
    core::Buffer storage(c, sizeof(one), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, core::MemoryUsage::Upload,
                         "mip_level_probe.storage_scale");
    core::Buffer uniform(c, sizeof(one), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, core::MemoryUsage::Upload,
                         "mip_level_probe.uniform_scale");
    core::upload_buffer(c, storage, std::as_bytes(std::span(&one, 1)));
    core::upload_buffer(c, uniform, std::as_bytes(std::span(&one, 1)));

    const Push push = push_of(quad);
    c.immediate([&](VkCommandBuffer cmd) {
      transition(cmd, core::image_barrier(levels, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                          VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                                          VK_ACCESS_2_TRANSFER_WRITE_BIT, 0, k_levels, 0, 1));
      for (uint32_t l = 0; l < k_levels; ++l) {
        const VkClearColorValue value{{16.0f * float(l) / 255.0f, 0.0f, 0.0f, 1.0f}};
        const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, l, 1, 0, 1};
        vkCmdClearColorImage(cmd, levels.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &value, 1, &range);
      }
      transition(cmd, core::image_barrier(levels, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                          VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                                          VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                          VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, 0, k_levels, 0, 1));
      transition(cmd, core::image_barrier(target, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                          VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                          VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, 0, 1, 0, 1));

      VkRenderingAttachmentInfo color{};
      color.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
      color.imageView = target.view();
      color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
      color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
      color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
      color.clearValue.color = {{-1.0f, 0.0f, 0.0f, 0.0f}};
      VkRenderingInfo rendering{};
      rendering.sType = VK_STRUCTURE_TYPE_RENDERING_INFO;
      rendering.renderArea = {{0, 0}, {k_size, k_size}};
      rendering.layerCount = 1;
      rendering.colorAttachmentCount = 1;
      rendering.pColorAttachments = &color;
      vkCmdBeginRendering(cmd, &rendering);
      pipeline.bind(cmd);
      const VkViewport viewport{0.0f, 0.0f, float(k_size), float(k_size), 0.0f, 1.0f};
      const VkRect2D scissor{{0, 0}, {k_size, k_size}};
      vkCmdSetViewport(cmd, 0, 1, &viewport);
      vkCmdSetScissor(cmd, 0, 1, &scissor);
      vkCmdSetCullMode(cmd, VK_CULL_MODE_NONE);
      vkCmdSetFrontFace(cmd, VK_FRONT_FACE_COUNTER_CLOCKWISE);
      core::DescriptorWriter(layout)
          .image(0, levels.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, sampler.handle())
          .buffer(1, storage.handle())
          .buffer(2, uniform.handle())
          .push(c, cmd, VK_PIPELINE_BIND_POINT_GRAPHICS);
      vkCmdPushConstants(cmd, layout.handle(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                         sizeof(push), &push);
      vkCmdDraw(cmd, 6, 1, 0, 0);
      vkCmdEndRendering(cmd);
      transition(cmd, core::image_barrier(target, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_GENERAL,
                                          VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                          VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                                          VK_ACCESS_2_MEMORY_READ_BIT, 0, 1, 0, 1));
    });
    const std::vector<std::byte> bytes = core::read_image(c, target, VK_IMAGE_LAYOUT_GENERAL);
    Probe probe;
    probe.level.resize(size_t{k_size} * k_size);
    std::memcpy(probe.level.data(), bytes.data(), probe.level.size() * sizeof(float));
    return probe;
  }
};

/// A square of 96 px rotated by 30 degrees over 3 texture repeats: 8 texels per
/// pixel in every direction, so every pixel's level is exactly 3. The rotation
/// makes the diagonal and the outer edges cross 2x2 quads at every phase.
Quad rotated_square() {
  Quad q;
  const glm::vec2 centre(64.0f, 64.0f);
  const float half = 48.0f, angle = 0.5235988f;
  const glm::vec2 ax(std::cos(angle), std::sin(angle)), ay(-std::sin(angle), std::cos(angle));
  const glm::vec2 corner[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (int i = 0; i < 4; ++i) {
    q.pixel[i] = centre + half * (corner[i].x * ax + corner[i].y * ay);
    q.w[i] = 1.0f;
    q.uv[i] = (corner[i] * 0.5f + 0.5f) * 3.0f;
  }
  return q;
}

/// A ground plane in perspective: the far edge 8x farther (w) than the near
/// one, so the level grows from about 1 at the bottom to about 7 at the top.
Quad perspective_ground() {
  Quad q;
  q.pixel[0] = {4.0f, 124.0f};
  q.pixel[1] = {124.0f, 124.0f};
  q.pixel[2] = {84.0f, 10.0f};
  q.pixel[3] = {44.0f, 10.0f};
  q.w[0] = q.w[1] = 1.0f;
  q.w[2] = q.w[3] = 8.0f;
  q.uv[0] = {0.0f, 0.0f};
  q.uv[1] = {1.0f, 0.0f};
  q.uv[2] = {1.0f, 16.0f};
  q.uv[3] = {0.0f, 16.0f};
  return q;
}

int level_of(float v) {
  return static_cast<int>(std::lround(v));
}

struct Mismatches {
  int covered = 0, wrong = 0, off_edge = 0;  // off_edge: wrong pixels farther than 4 px from any triangle edge
  int max_level = -1;
};

double distance_to_segment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 ab = b - a;
  const float t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
  return glm::length(p - (a + t * ab));
}

double distance_to_edges(const Quad& q, glm::vec2 p) {
  double d = distance_to_segment(p, q.pixel[0], q.pixel[2]);  // the shared diagonal
  for (int i = 0; i < 4; ++i) d = std::min(d, distance_to_segment(p, q.pixel[i], q.pixel[(i + 1) % 4]));
  return d;
}

/// Every covered pixel against its footprint's level: within +-1 and only
/// where the footprint lies within `tolerance` of a boundary between levels.
Mismatches compare(const Quad& q, const Probe& p, double tolerance) {
  Mismatches m;
  for (int y = 0; y < int(k_size); ++y)
    for (int x = 0; x < int(k_size); ++x) {
      const float v = p.level[size_t(y) * k_size + x];
      const auto lod = footprint_lod(q, x, y);
      if (v < -0.5f || !lod) continue;  // background, or the rasterizer and the model disagree on coverage
      ++m.covered;
      const int level = level_of(v);
      m.max_level = std::max(m.max_level, level);
      const double clamped = std::clamp(*lod, 0.0, double(k_levels - 1));
      // Nearest-mip selection reads round(lod); a footprint within `tolerance`
      // of the boundary may read the next level (approximated derivatives).
      const bool ok = std::abs(level - clamped) <= 0.5 + tolerance;
      if (!ok) {
        ++m.wrong;
        if (distance_to_edges(q, {float(x) + 0.5f, float(y) + 0.5f}) > 4.0) ++m.off_edge;
      }
    }
  return m;
}

/// Covered pixels whose level differs by more than one from a covered
/// 4-neighbour. The footprint changes by far less than a level per pixel in
/// both quads, so a jump marks a pixel (on an edge) that read the wrong level.
int neighbour_jumps(const Probe& p) {
  int n = 0;
  const auto at = [&](int x, int y) { return p.level[size_t(y) * k_size + size_t(x)]; };
  for (int y = 1; y + 1 < int(k_size); ++y)
    for (int x = 1; x + 1 < int(k_size); ++x) {
      if (at(x, y) < -0.5f) continue;
      const int level = level_of(at(x, y));
      bool jump = false;
      for (auto [dx, dy] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
        const float v = at(x + dx, y + dy);
        if (v > -0.5f && std::abs(level_of(v) - level) > 1) jump = true;
      }
      n += jump ? 1 : 0;
    }
  return n;
}

}  // namespace

TEST_F(HelperLaneLodTest, ConstantFootprintReadsOneLevelEverywhereFromVaryingsPushAndUniforms) {
  const Quad q = rotated_square();
  for (Source s : {Source::None, Source::PushConstant, Source::UniformBuffer}) {
    const Probe p = render(q, s);
    const Mismatches m = compare(q, p, 0.05);
    EXPECT_GT(m.covered, 6000) << name(s);
    EXPECT_EQ(m.wrong, 0) << name(s) << ": pixels not at the footprint's level (3)";
    EXPECT_EQ(neighbour_jumps(p), 0) << name(s);
  }
}

TEST_F(HelperLaneLodTest, PerspectiveFootprintReadsItsLevelFromVaryingsPushAndUniforms) {
  const Quad q = perspective_ground();
  for (Source s : {Source::None, Source::PushConstant, Source::UniformBuffer}) {
    const Probe p = render(q, s);
    // 0.5: llvmpipe approximates the derivative length (up to half a level on
    // diagonal gradients) and takes it once per 2x2 quad.
    const Mismatches m = compare(q, p, 0.5);
    EXPECT_GT(m.covered, 5000) << name(s);
    EXPECT_EQ(m.wrong, 0) << name(s);
    EXPECT_GE(m.max_level, 5) << name(s) << ": the far end should be minified";
    EXPECT_EQ(neighbour_jumps(p), 0) << name(s);
  }
}

TEST_F(HelperLaneLodTest, StorageBufferLoadsInHelperLanes) {
  const Quad q = rotated_square();
  const Probe p = render(q, Source::StorageBuffer);
  const Mismatches m = compare(q, p, 0.05);
  const core::DeviceInfo& info = ctx().info();
  std::printf(
      "helper-lane probe (%s, %s): storage-buffer source, %d of %d pixels at a wrong level "
      "(%d farther than 4 px from a triangle edge), coarsest level read %d\n",
      info.name.c_str(), info.driver_info.c_str(), m.wrong, m.covered, m.off_edge, m.max_level);
  // Wherever it shows, the defect is confined to the pixels near an edge: the
  // 2x2 quads that hold helper lanes, widened on llvmpipe to the 8-lane vector
  // (two quads) that shares one level of detail (wrong pixels reach 3.2 px).
  EXPECT_EQ(m.off_edge, 0);
  if (core::driver_quirks(info).zero_storage_loads_in_helper_lanes) {
    // docs/raster-fidelity.md: Mesa 22.x llvmpipe loads storage buffers only in
    // covered lanes and gives helper lanes 0. If this starts to fail, the driver
    // was fixed: update the document (the workaround stays correct).
    EXPECT_GT(m.wrong, 100);
    EXPECT_GT(neighbour_jumps(p), 100);
    EXPECT_EQ(m.max_level, int(k_levels) - 1) << "helpers' UV (0, 0): the coarsest level";
  }
}
