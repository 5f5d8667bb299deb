#include "passes/atmosphere/lut_readback.hpp"

#include "engine/core/formats.hpp"

#include "rendergraph/executor/imports.hpp"

#include "engine/core/context.hpp"
#include "engine/core/image.hpp"
#include "rendergraph/executor/pass_context.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace skyglass::passes::atmosphere {
namespace {

constexpr rg::ResourceState k_untouched{VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED};
constexpr rg::ResourceState k_host_written{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_WRITE_BIT,
                                           VK_IMAGE_LAYOUT_UNDEFINED};
constexpr rg::ResourceState k_host_read{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT,
                                        VK_IMAGE_LAYOUT_UNDEFINED};

float half_to_float(uint16_t h) {
  const uint32_t sign = (h >> 15) & 1u, exponent = (h >> 10) & 0x1fu, mantissa = h & 0x3ffu;
  float v;
  if (exponent == 0)
    v = std::ldexp(float(mantissa), -24);
  else if (exponent == 31)
    v = mantissa ? NAN : INFINITY;
  else
    v = std::ldexp(float(mantissa | 0x400u), int(exponent) - 25);
  return sign ? -v : v;
}

struct Copy {
  rg::ImageHandle image;
  rg::BufferHandle buffer;
};

void add_readback(rg::RenderGraph& graph, const std::vector<Copy>& copies) {
  struct Data {
    std::vector<Copy> copies;
  };
  graph.add_pass<Data>(
      "atmosphere.readback", rg::PassType::Transfer,
      [&](rg::PassBuilder& b, Data& d) {
        for (const Copy& c : copies)
          d.copies.push_back({b.read(c.image, rg::Access::TransferSrc), b.write(c.buffer, rg::Access::TransferDst)});
        b.set_side_effect();
      },
      [](const Data& d, rg::PassContext& pc) {
        for (const Copy& c : d.copies) {
          const core::Image& image = pc.image(c.image);
          VkBufferImageCopy region{};
          region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
          region.imageExtent = image.extent();
          vkCmdCopyImageToBuffer(pc.cmd(), image.handle(), pc.layout(c.image), pc.buffer(c.buffer).handle(), 1,
                                 &region);
        }
      });
}

// Appends one frame's statistics to a run's (adaptive runs execute several frames).
void append(rg::FrameStats& total, const rg::FrameStats& frame) {
  total.passes.insert(total.passes.end(), frame.passes.begin(), frame.passes.end());
  total.culled.insert(total.culled.end(), frame.culled.begin(), frame.culled.end());
  total.skipped.insert(total.skipped.end(), frame.skipped.begin(), frame.skipped.end());
  total.frame_wall_ms += frame.frame_wall_ms;
  total.transient_bytes = std::max(total.transient_bytes, frame.transient_bytes);
  total.persistent_bytes = std::max(total.persistent_bytes, frame.persistent_bytes);
}

// Adaptive orders: one frame per order k = 2, 3, ... Earlier orders keep their
// cache keys, so frame k runs only order k's three nodes (plus, in frame 2, the
// single-scattering steps) and the measurement of its contribution, read back
// after the frame. Stops at the first order whose largest relative contribution
// is below epsilon (that order is kept: it has been computed), or at max_orders.
void resolve_adaptive_orders(core::Context& ctx, rg::Executor& executor, AtmosphereLuts& luts, bool time_each_pass,
                             LutCache* cache, PrecomputeRun& run) {
  const atmo::LutSettings& s = luts.settings();
  const char* name = "atmosphere.order_contribution";
  core::Buffer result(ctx, OrderContributionNode::k_result_bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                      core::MemoryUsage::Readback, name);
  uint32_t k = 2;
  for (;; ++k) {
    std::memset(result.mapped(), 0, OrderContributionNode::k_result_bytes);
    rg::RenderGraph graph;
    const LutHandles h = luts.add(graph, k);
    luts.add_order_contribution(graph, h, rg::import_buffer(graph, result, k_host_written, k_host_read));
    // Only the single-scattering steps can come from the disk: the orders are being measured.
    if (cache) {
      const std::vector<std::string> restored = cache->restore(luts, graph, executor.pool(), k);
      run.restored.insert(run.restored.end(), restored.begin(), restored.end());
    }
    const rg::CompileResult compiled = rg::compile(graph, executor.compile_context(graph));
    if (!compiled.ok()) throw std::logic_error("adaptive atmosphere graph does not compile:\n" + compiled.error_text());
    append(run.stats, executor.execute(graph, *compiled.graph, rg::ExecuteOptions{time_each_pass}));
    const double c = OrderContributionNode::contribution(result.mapped());
    run.order_contributions.push_back(c);
    if (!(c >= s.epsilon) || k >= s.max_orders) break;  // NaN stops too rather than looping to the cap
  }
  luts.set_adaptive_orders(k);
}

}  // namespace

std::vector<float> table_floats(const void* data, size_t texels, VkFormat format) {
  std::vector<float> out(texels * 4);
  if (format == VK_FORMAT_R16G16B16A16_SFLOAT) {
    const auto* h = static_cast<const uint16_t*>(data);
    for (size_t i = 0; i < out.size(); ++i) out[i] = half_to_float(h[i]);
  } else {
    std::memcpy(out.data(), data, out.size() * sizeof(float));
  }
  return out;
}

void decode_log_table(HostTable& t) {
  // The sky-ray half of each slice's mu rows holds the logarithm of its values
  // (lookups.glsl, encode_table); the host sees radiance. Alpha is unused.
  const size_t row = size_t(t.width) * 4;
  for (size_t i = 0; i < t.rgba.size(); i += 4) {
    const size_t mu_index = (i / row) % t.height;
    if (mu_index < t.height / 2) continue;  // ground rays: linear
    for (size_t c = 0; c < 3; ++c) t.rgba[i + c] = std::exp(t.rgba[i + c]);
  }
}

PrecomputeRun run_frame(core::Context& ctx, rg::Executor& executor, AtmosphereLuts& luts,
                        const SkyQueryNode* query_node, const RunRequest& request) {
  PrecomputeRun run;
  if (luts.settings().adaptive && !request.orders && luts.adaptive_orders() == 0) {
    if (request.cache)
      if (const std::optional<uint32_t> orders = request.cache->adaptive_orders(luts)) {
        luts.set_adaptive_orders(*orders);
        run.orders_from_cache = true;
      }
    if (luts.adaptive_orders() == 0) {
      resolve_adaptive_orders(ctx, executor, luts, request.time_each_pass, request.cache, run);
      if (request.cache) request.cache->store_adaptive_orders(luts, luts.adaptive_orders());
    }
  }
  rg::RenderGraph graph;
  const uint32_t orders =
      request.orders.value_or(luts.settings().adaptive ? luts.adaptive_orders() : luts.settings().orders);
  const LutHandles h = luts.add(graph, orders);
  // Host buffers of this graph, imported under their names (alive until it has executed).
  std::vector<std::unique_ptr<core::Buffer>> buffers;
  const auto make_buffer = [&](const std::string& name, VkDeviceSize size, VkBufferUsageFlags usage,
                               core::MemoryUsage memory) -> core::Buffer& {
    buffers.push_back(std::make_unique<core::Buffer>(ctx, size, usage, memory, name));
    return *buffers.back();
  };

  core::Buffer* results = nullptr;
  if (!request.queries.empty()) {
    if (!query_node) throw std::invalid_argument("run_frame: queries need a SkyQueryNode");
    const VkDeviceSize in_bytes = request.queries.size() * sizeof(glm::vec4);
    core::Buffer& in = make_buffer("atmosphere.queries", in_bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                   core::MemoryUsage::Upload);
    std::memcpy(in.mapped(), request.queries.data(), in_bytes);
    results = &make_buffer("atmosphere.results", in_bytes * SkyQueryNode::k_vec4_per_result,
                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, core::MemoryUsage::Readback);
    const rg::BufferHandle q = rg::import_buffer(graph, in, k_host_written);
    const rg::BufferHandle r = rg::import_buffer(graph, *results, k_untouched, k_host_read);
    query_node->add(graph, h, luts.sampler().handle(), q, r, uint32_t(request.queries.size()), request.mode);
  }

  struct Table {
    const char* name;
    rg::ImageHandle image;
    rg::ImageDesc desc;
  };
  std::vector<Table> tables;
  if (request.read_tables) {
    std::vector<Copy> copies;
    for (auto [name, image] : {std::pair{"transmittance", h.transmittance}, std::pair{"scattering", h.scattering},
                               std::pair{"single_mie", h.single_mie}, std::pair{"irradiance", h.irradiance}}) {
      const rg::ImageDesc& desc = graph.resources()[image.index].image;
      const std::string buffer_name = std::string("atmosphere.readback.") + name;
      core::Buffer& b = make_buffer(buffer_name, VkDeviceSize(desc.width) * desc.height * desc.depth *
                                                     core::format_texel_size(desc.format),
                                    VK_BUFFER_USAGE_TRANSFER_DST_BIT, core::MemoryUsage::Readback);
      copies.push_back({image, rg::import_buffer(graph, b, k_untouched, k_host_read)});
      tables.push_back({name, image, desc});
    }
    add_readback(graph, copies);
  }

  if (request.cache) {
    const std::vector<std::string> restored = request.cache->restore(luts, graph, executor.pool(), orders);
    run.restored.insert(run.restored.end(), restored.begin(), restored.end());
  }
  const rg::CompileResult compiled = rg::compile(graph, executor.compile_context(graph));
  if (!compiled.ok()) throw std::logic_error("atmosphere graph does not compile:\n" + compiled.error_text());

  run.orders = orders;
  append(run.stats, executor.execute(graph, *compiled.graph, rg::ExecuteOptions{request.time_each_pass}));
  if (request.cache) run.stored = request.cache->store(luts, graph, executor.pool(), orders);
  if (results) {
    run.results.resize(request.queries.size() * SkyQueryNode::k_vec4_per_result);
    std::memcpy(run.results.data(), results->mapped(), run.results.size() * sizeof(glm::vec4));
  }
  if (request.read_tables) {
    HostLuts host;
    for (size_t i = 0; i < tables.size(); ++i) {
      const core::Buffer& b = *buffers[buffers.size() - tables.size() + i];
      HostTable t{tables[i].desc.width, tables[i].desc.height, tables[i].desc.depth, {}};
      t.rgba = table_floats(b.mapped(), size_t(t.width) * t.height * t.depth, tables[i].desc.format);
      if (i == 1 || i == 2) decode_log_table(t);
      HostTable* slot[] = {&host.transmittance, &host.scattering, &host.single_mie, &host.irradiance};
      *slot[i] = std::move(t);
    }
    run.tables = std::move(host);
  }
  return run;
}

}  // namespace skyglass::passes::atmosphere
