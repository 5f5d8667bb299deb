#include "passes/transparency/list_transparency.hpp"

#include "rendergraph/executor/imports.hpp"

#include "engine/core/context.hpp"
#include "engine/core/image.hpp"
#include "engine/core/transfer.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "rendergraph/executor/resource_pool.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/bindings.hpp"
#include "shaders/shared/transparency_types.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace skyglass::passes {
namespace {

constexpr VkDeviceSize k_guard_bytes = 256;
constexpr uint32_t k_guard_word = 0x5eed5eedu;

// Scene buffers and host-written uniforms need no barrier before the frame.
constexpr rg::ResourceState k_ready{VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED};
constexpr rg::ResourceState k_host_written{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_WRITE_BIT,
                                           VK_IMAGE_LAYOUT_UNDEFINED};
constexpr rg::ResourceState k_host_read{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT,
                                        VK_IMAGE_LAYOUT_UNDEFINED};

// "list.<what>" or "reference.<what>": the technique's buffers, and the graph
// resources they are imported as.
std::string buffer_name(bool reference, const char* what) {
  return std::string(reference ? "reference." : "list.") + what;
}

using shaders::ShaderId;

TransparentShaders insert_shaders(bool reference) {
  if (reference)
    return {ShaderId::transparent_reference_insert_plain_frag, ShaderId::transparent_reference_insert_atmosphere_frag,
            ShaderId::transparent_reference_insert_atmosphere_fast_frag};
  return {ShaderId::transparent_list_insert_plain_frag, ShaderId::transparent_list_insert_atmosphere_frag,
          ShaderId::transparent_list_insert_atmosphere_fast_frag};
}

// The resolve variant that sorts K = list_depth entries per walk.
ShaderId resolve_shader(bool reference, uint32_t list_depth) {
  if (reference) return ShaderId::transparent_reference_resolve_comp;
  switch (list_depth) {
    case 8:
      return ShaderId::transparent_list_resolve_k8_comp;
    case 16:
      return ShaderId::transparent_list_resolve_k16_comp;
    case 32:
      return ShaderId::transparent_list_resolve_k32_comp;
  }
  throw std::invalid_argument("linked-list depth K must be 8, 16 or 32, got " + std::to_string(list_depth));
}

constexpr double k_depths[] = {8, 16, 32};
constexpr double k_switch[] = {0, 1};
constexpr KnobSpec k_depth{"list-depth", "fragments kept sorted per walk of a pixel's list (K)", 16, 8, 32, true,
                           k_depths};
constexpr KnobSpec k_rounds{
    "list-rounds", "walks per pixel; fragments beyond K x rounds merge into a tail layer", 4, 1, 1024, true};
constexpr KnobSpec k_initial{
    "initial-nodes-per-pixel", "fragment pool nodes per pixel of the first frame", 4, 1.0 / 64.0, 1024, false};
constexpr KnobSpec k_budget{
    "pool-budget-bytes",       "most memory of the fragment pool (beyond it fragments are lost)",
    double(uint64_t(1) << 30), 4096,
    double(uint64_t(1) << 48), true};
constexpr KnobSpec k_rerender{
    "rerender-on-overflow", "1 renders a frame that overflowed the pool again", 1, 0, 1, true, k_switch};
// The reference sorts every list completely: K and the rounds do not apply.
constexpr KnobSpec k_list_knobs[] = {k_depth, k_rounds, k_initial, k_budget, k_rerender};
constexpr KnobSpec k_reference_knobs[] = {k_initial, k_budget, k_rerender};

std::vector<core::DescriptorBinding> insert_bindings() {
  constexpr VkShaderStageFlags fs = VK_SHADER_STAGE_FRAGMENT_BIT;
  return {{LIST_INSERT_BINDING_UNIFORMS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, fs},
          {LIST_INSERT_BINDING_HEADS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, fs},
          {LIST_INSERT_BINDING_COUNTERS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, fs},
          {LIST_INSERT_BINDING_OCCUPIED, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, fs}};
}

}  // namespace

std::span<const KnobSpec> list_knobs(bool reference) {
  if (reference) return k_reference_knobs;
  return k_list_knobs;
}

ListSettings ListSettings::from(const KnobValues& knobs, bool reference) {
  const std::span<const KnobSpec> specs = list_knobs(reference);
  ListSettings s;
  if (!reference) {
    s.list_depth = uint32_t(knob(knobs, specs, "list-depth"));
    s.list_rounds = uint32_t(knob(knobs, specs, "list-rounds"));
  }
  s.initial_nodes_per_pixel = knob(knobs, specs, "initial-nodes-per-pixel");
  s.pool_budget_bytes = uint64_t(knob(knobs, specs, "pool-budget-bytes"));
  s.rerender_on_overflow = knob(knobs, specs, "rerender-on-overflow") != 0.0;
  return s;
}

ListTransparency::ListTransparency(core::Context& ctx, bool reference, const ListSettings& settings)
    : ctx_(ctx),
      reference_(reference),
      settings_(settings),
      geometry_(ctx, TransparentGeometryDesc{reference ? "transparency.reference" : "transparency.linked_list",
                                             insert_shaders(reference),
                                             {},
                                             {},
                                             insert_bindings()}),
      resolve_layout_(
          ctx, reference ? "transparency.reference.resolve" : "transparency.linked_list.resolve",
          {{LIST_RESOLVE_BINDING_UNIFORMS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
           {LIST_RESOLVE_BINDING_HEADS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
           {LIST_RESOLVE_BINDING_COUNTERS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
           {LIST_RESOLVE_BINDING_RADIANCE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT},
           {LIST_RESOLVE_BINDING_OCCUPIED, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}}),
      counters_(ctx, LIST_COUNTER_COUNT * sizeof(uint32_t),
                VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, core::MemoryUsage::Readback,
                buffer_name(reference, "counters")),
      uniforms_(ctx, sizeof(gpu::ListUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, core::MemoryUsage::Upload,
                buffer_name(reference, "uniforms")) {
  if (!ctx.has_feature_buffer_device_address())
    throw std::runtime_error("the " + std::string(reference ? "reference" : "linked-list") +
                             " transparency needs the bufferDeviceAddress feature, which device '" +
                             ctx.info().name + "' lacks; use --transparency wboit or forward");
  // ListSettings::from() gives checked values; these guard a hand-built ListSettings.
  if (!reference && (settings.list_rounds < 1 || settings.list_rounds > 1024))
    throw std::invalid_argument("linked-list rounds must be in 1..1024, got " + std::to_string(settings.list_rounds));
  if (!(settings.initial_nodes_per_pixel > 0.0) || settings.pool_budget_bytes < 4096)
    throw std::invalid_argument("the fragment pool needs initial-nodes-per-pixel > 0 and a budget of >= 4096 bytes");
  // The resolve is a compute pass: llvmpipe 22.3 mis-executed every list walk
  // after the first one in a fragment shader (it stopped after one node), while
  // compute invocations walk the same lists correctly.
  core::ComputePipelineDesc desc;
  desc.name = reference ? "transparency.reference.resolve" : "transparency.linked_list.resolve";
  desc.shader = shaders::name(resolve_shader(reference, settings.list_depth));
  resolve_ = core::Pipeline(ctx, resolve_layout_, desc);
  stats_.technique = technique_name(reference ? Transparency::Reference : Transparency::LinkedList);
}

uint32_t ListTransparency::node_bytes() const { return reference_ ? LIST_NODE_FP32_BYTES : LIST_NODE_BYTES; }

void ListTransparency::allocate_pool(uint64_t capacity) {
  pool_ = core::Buffer();  // free the old pool first: the budget counts one pool
  const VkDeviceSize bytes = capacity * node_bytes() + k_guard_bytes;
  pool_ = core::Buffer(ctx_, bytes,
                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT |
                           VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                       core::MemoryUsage::DeviceLocal, buffer_name(reference_, "pool"));
  std::vector<uint32_t> guard(k_guard_bytes / sizeof(uint32_t), k_guard_word);
  core::upload_buffer(ctx_, pool_, std::as_bytes(std::span(guard)), capacity * node_bytes());
  pool_capacity_ = capacity;
}

void ListTransparency::ensure_buffers(uint32_t width, uint32_t height) {
  if (!sizer_) {
    const uint64_t pixels = uint64_t(width) * height;
    const uint64_t budget_nodes = std::min<uint64_t>(settings_.pool_budget_bytes / node_bytes(), 0xfffffffeull);
    sizer_ = std::make_unique<FragmentPoolSizer>(
        uint64_t(std::ceil(double(settings_.initial_nodes_per_pixel) * double(pixels))), budget_nodes,
        std::min<uint64_t>(4096, budget_nodes));
  }
  if (!pool_.handle() || pool_capacity_ != sizer_->capacity()) allocate_pool(sizer_->capacity());
  if (width != width_ || height != height_) {
    heads_ = core::Buffer(ctx_, VkDeviceSize(width) * height * sizeof(uint32_t),
                          VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                          core::MemoryUsage::DeviceLocal, buffer_name(reference_, "heads"));
    occupied_ = core::Buffer(ctx_, (LIST_OCCUPIED_HEADER_WORDS + VkDeviceSize(width) * height) * sizeof(uint32_t),
                             VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT |
                                 VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                             core::MemoryUsage::DeviceLocal, buffer_name(reference_, "occupied"));
    width_ = width;
    height_ = height;
  }
  gpu::ListUniforms u{};
  const VkDeviceAddress address = pool_.device_address();
  u.pool = glm::uvec4(uint32_t(address), uint32_t(address >> 32), uint32_t(pool_capacity_), width);
  u.params = glm::uvec4(height, settings_.list_depth, reference_ ? 1u : 0u, settings_.list_rounds);
  std::memcpy(uniforms_.mapped(), &u, sizeof(u));
}

rg::ImageHandle ListTransparency::add(rg::RenderGraph& graph, const TransparencyInputs& in) {
  ensure_buffers(in.width, in.height);
  const std::string prefix = reference_ ? "reference" : "list";  // the passes' names
  const rg::BufferHandle heads = rg::import_buffer(graph, heads_, k_ready);
  const rg::BufferHandle counters = rg::import_buffer(graph, counters_, k_ready, k_host_read);
  const rg::BufferHandle uniforms = rg::import_buffer(graph, uniforms_, k_host_written);
  const rg::BufferHandle pool = rg::import_buffer(graph, pool_, k_ready);
  const rg::BufferHandle occupied = rg::import_buffer(graph, occupied_, k_ready);

  struct Clear {
    rg::BufferHandle heads, counters, occupied;
  };
  const Clear& clear = graph.add_pass<Clear>(
      prefix + ".clear", rg::PassType::Transfer,
      [&](rg::PassBuilder& b, Clear& d) {
        d.heads = b.write(heads, rg::Access::TransferDst);
        d.counters = b.write(counters, rg::Access::TransferDst);
        d.occupied = b.write(occupied, rg::Access::TransferDst);
      },
      [](const Clear& d, rg::PassContext& pc) {
        vkCmdFillBuffer(pc.cmd(), pc.buffer(d.heads).handle(), 0, VK_WHOLE_SIZE, LIST_END);
        vkCmdFillBuffer(pc.cmd(), pc.buffer(d.counters).handle(), 0, VK_WHOLE_SIZE, 0u);
        // An empty dispatch (0 x 1 x 1) and no pixels; the pixel slots need no clear.
        const std::array<uint32_t, LIST_OCCUPIED_HEADER_WORDS> header{0u, 1u, 1u, 0u};
        vkCmdUpdateBuffer(pc.cmd(), pc.buffer(d.occupied).handle(), 0, sizeof(header), header.data());
      });

  struct Insert {
    TransparencyInputs in;
    std::vector<uint32_t> order;
    rg::BufferHandle heads, counters, uniforms, pool, occupied;
  };
  const Insert& insert = graph.add_pass<Insert>(
      prefix + ".insert", rg::PassType::Graphics,
      [&](rg::PassBuilder& b, Insert& d) {
        d.in = geometry_.declare(b, in);
        d.order = scene_order(*in.draws);
        d.uniforms = b.read(uniforms, rg::Access::UniformBuffer, rg::Stage::Fragment);
        d.heads = b.write(clear.heads, rg::Access::StorageBufferWrite, rg::Stage::Fragment);
        d.counters = b.write(clear.counters, rg::Access::StorageBufferWrite, rg::Stage::Fragment);
        d.pool = b.write(pool, rg::Access::StorageBufferWrite, rg::Stage::Fragment);
        d.occupied = b.write(clear.occupied, rg::Access::StorageBufferWrite, rg::Stage::Fragment);
      },
      [this](const Insert& d, rg::PassContext& pc) {
        geometry_.draw(pc, d.in, {}, d.order, [&](core::DescriptorWriter& w) {
          w.buffer(LIST_INSERT_BINDING_UNIFORMS, pc.buffer(d.uniforms).handle())
              .buffer(LIST_INSERT_BINDING_HEADS, pc.buffer(d.heads).handle())
              .buffer(LIST_INSERT_BINDING_COUNTERS, pc.buffer(d.counters).handle())
              .buffer(LIST_INSERT_BINDING_OCCUPIED, pc.buffer(d.occupied).handle());
        });
      });

  struct Resolve {
    rg::BufferHandle heads, counters, uniforms, pool, occupied;
    rg::ImageHandle radiance;
  };
  const Resolve& resolve = graph.add_pass<Resolve>(
      prefix + ".resolve", rg::PassType::Compute,
      [&](rg::PassBuilder& b, Resolve& d) {
        d.uniforms = b.read(uniforms, rg::Access::UniformBuffer, rg::Stage::Compute);
        d.heads = b.read(insert.heads, rg::Access::StorageBufferRead, rg::Stage::Compute);
        d.pool = b.read(insert.pool, rg::Access::StorageBufferRead, rg::Stage::Compute);
        d.counters = b.write(insert.counters, rg::Access::StorageBufferWrite, rg::Stage::Compute);
        d.radiance = b.write(in.radiance, rg::Access::StorageImageReadWrite, rg::Stage::Compute);
        // The insert pass sized the dispatch: one invocation per occupied pixel.
        d.occupied = b.read(insert.occupied, rg::Access::StorageBufferRead, rg::Stage::Compute);
        b.read(insert.occupied, rg::Access::IndirectBuffer);
      },
      [this](const Resolve& d, rg::PassContext& pc) {
        VkCommandBuffer cmd = pc.cmd();
        resolve_.bind(cmd);
        core::DescriptorWriter(resolve_layout_)
            .buffer(LIST_RESOLVE_BINDING_UNIFORMS, pc.buffer(d.uniforms).handle())
            .buffer(LIST_RESOLVE_BINDING_HEADS, pc.buffer(d.heads).handle())
            .buffer(LIST_RESOLVE_BINDING_COUNTERS, pc.buffer(d.counters).handle())
            .image(LIST_RESOLVE_BINDING_RADIANCE, pc.image(d.radiance).view(), pc.layout(d.radiance))
            .buffer(LIST_RESOLVE_BINDING_OCCUPIED, pc.buffer(d.occupied).handle())
            .push(pc.context(), cmd, VK_PIPELINE_BIND_POINT_COMPUTE);
        vkCmdDispatchIndirect(cmd, pc.buffer(d.occupied).handle(), 0);
      });
  return resolve.radiance;
}


bool ListTransparency::after_frame() {
  uint32_t counters[LIST_COUNTER_COUNT];
  std::memcpy(counters, counters_.mapped(), sizeof(counters));
  const uint64_t requested = counters[LIST_COUNTER_ALLOCATED];
  const uint64_t rendered_capacity = pool_capacity_;
  stats_.fragments = requested;
  stats_.lost = requested > rendered_capacity ? requested - rendered_capacity : 0;
  stats_.memory_bytes = pool_.size() + heads_.size() + counters_.size() + uniforms_.size() + occupied_.size();
  stats_.figures["merged"] = double(counters[LIST_COUNTER_MERGED]);
  stats_.figures["pool-nodes"] = double(rendered_capacity);
  stats_.figures["pool-bytes"] = double(pool_.size());
  stats_.figures["pool-occupancy"] =
      rendered_capacity ? double(std::min(requested, rendered_capacity)) / double(rendered_capacity) : 0.0;
  const FragmentPoolDecision decision = sizer_->after_frame(requested);
  // The pool is resized in the next add(); a lost fragment makes this frame render again.
  if (decision.rerender && settings_.rerender_on_overflow) {
    ++stats_.renders;
    return true;
  }
  return false;
}

bool ListTransparency::guard_intact() const {
  const std::vector<std::byte> guard = core::read_buffer(ctx_, pool_, pool_capacity_ * node_bytes(), k_guard_bytes);
  for (size_t i = 0; i + sizeof(uint32_t) <= guard.size(); i += sizeof(uint32_t)) {
    uint32_t word;
    std::memcpy(&word, guard.data() + i, sizeof(word));
    if (word != k_guard_word) return false;
  }
  return true;
}

std::string ListTransparency::summary() const {
  const TransparencyStats& t = stats_;
  char line[256];
  std::snprintf(line, sizeof line,
                "%llu fragments, %llu lost, %llu merged beyond K, pool %llu nodes (%.1f MiB, %d %% used), %u render(s)",
                (unsigned long long)t.fragments, (unsigned long long)t.lost, (unsigned long long)t.figure("merged"),
                (unsigned long long)t.figure("pool-nodes"), t.figure("pool-bytes") / (1024.0 * 1024.0),
                int(t.figure("pool-occupancy") * 100.0 + 0.5), t.renders);
  return line;
}

}  // namespace skyglass::passes
