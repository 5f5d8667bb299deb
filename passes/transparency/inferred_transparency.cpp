#include "passes/transparency/inferred_transparency.hpp"

#include "engine/core/formats.hpp"
#include "engine/core/image.hpp"
#include "passes/atmosphere/frame_blocks.hpp"
#include "passes/gbuffer_node.hpp"
#include "passes/plain_lighting_node.hpp"
#include "passes/render_target.hpp"
#include "passes/transparency/forward_transparency.hpp"
#include "rendergraph/executor/imports.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "rendergraph/executor/resource_pool.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/bindings.hpp"
#include "shaders/shared/transparency_types.hpp"

#include <array>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace skyglass::passes {
namespace {

using shaders::ShaderId;

constexpr VkShaderStageFlags k_fragment = VK_SHADER_STAGE_FRAGMENT_BIT;
constexpr rg::ResourceState k_ready{VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_UNDEFINED};
constexpr rg::ResourceState k_host_read{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT,
                                        VK_IMAGE_LAYOUT_UNDEFINED};

// The G-buffer targets, in the order of inferred_gbuffer.frag's outputs.
constexpr std::array<VkFormat, 5> k_gbuffer_formats{InferredTransparency::k_albedo_format, GbufferNode::k_normal_format,
                                                    GbufferNode::k_material_format, GbufferNode::k_emissive_format,
                                                    InferredTransparency::k_dsf_format};
constexpr std::array<const char*, 5> k_gbuffer_names{"inferred.albedo", "inferred.normal", "inferred.material",
                                                     "inferred.emissive", "inferred.dsf"};
constexpr uint32_t k_dsf = 4;

// The lighting pass's binding of each G-buffer target, in k_gbuffer_formats' order.
constexpr std::array<uint32_t, 5> k_gbuffer_bindings{INFERRED_LIGHTING_BINDING_ALBEDO, INFERRED_LIGHTING_BINDING_NORMAL,
                                                     INFERRED_LIGHTING_BINDING_MATERIAL,
                                                     INFERRED_LIGHTING_BINDING_EMISSIVE, INFERRED_LIGHTING_BINDING_DSF};

std::vector<core::DescriptorBinding> material_bindings() {
  return {{INFERRED_MATERIAL_BINDING_INTERCEPT, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, k_fragment},
          {INFERRED_MATERIAL_BINDING_SLOPE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, k_fragment},
          {INFERRED_MATERIAL_BINDING_DSF, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, k_fragment},
          {INFERRED_MATERIAL_BINDING_COUNTERS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, k_fragment}};
}

// What the lighting pass reads of the environment: the full-path tables (inferred
// lighting has no fast-path variant).
constexpr LightingInput k_lighting_inputs = LightingInput::Uniforms | LightingInput::Transmittance |
                                            LightingInput::Scattering | LightingInput::Irradiance |
                                            LightingInput::Shadow;

// INFERRED_LIGHTING_BINDING_* (camera, inferred G-buffer, depth) and the environment's.
std::vector<core::DescriptorBinding> lighting_bindings(bool atmosphere) {
  constexpr VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  std::vector<core::DescriptorBinding> b{
      {INFERRED_LIGHTING_BINDING_CAMERA, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, k_fragment}};
  for (uint32_t binding : k_gbuffer_bindings) b.push_back({binding, sampled, k_fragment});
  b.push_back({INFERRED_LIGHTING_BINDING_DEPTH, sampled, k_fragment});
  const std::vector<core::DescriptorBinding> env =
      LightingLayout{atmosphere, false, k_lighting_inputs}.bindings(k_fragment);
  b.insert(b.end(), env.begin(), env.end());
  return b;
}

core::Pipeline fullscreen_pipeline(core::Context& ctx, const core::PipelineLayout& layout, const std::string& name,
                                   ShaderId shader, std::vector<VkFormat> colors, bool writes_depth) {
  core::GraphicsPipelineDesc desc;
  desc.name = name;
  desc.vertex_shader = shaders::name(ShaderId::fullscreen_vert);
  desc.fragment_shader = shaders::name(shader);
  desc.color_formats = std::move(colors);
  if (writes_depth) {
    desc.depth_test = true;  // depth writes need the test enabled; ALWAYS passes
    desc.depth_write = true;
    desc.depth_compare = VK_COMPARE_OP_ALWAYS;
    desc.depth_format = GbufferNode::k_depth_format;
  }
  return core::Pipeline(ctx, layout, desc);
}

constexpr double k_scales[] = {1, 2, 4};
constexpr KnobSpec k_knobs[] = {
    {"inferred-lighting-scale",
     "output pixels per lighting texel and axis (lighting at 1/scale of the output resolution)", 1, 1, 4, true,
     k_scales},
};

uint32_t checked_scale(uint32_t scale) {
  if (scale != 1 && scale != 2 && scale != 4)
    throw std::invalid_argument("inferred lighting scale must be 1, 2 or 4 (output pixels per lighting texel), got " +
                                std::to_string(scale));
  return scale;
}

}  // namespace

std::span<const KnobSpec> inferred_knobs() {
  return k_knobs;
}

InferredTransparency::InferredTransparency(core::Context& ctx, const KnobValues& knobs)
    : InferredTransparency(ctx, uint32_t(knob(knobs, k_knobs, "inferred-lighting-scale"))) {}

InferredTransparency::InferredTransparency(core::Context& ctx, uint32_t lighting_scale)
    : scale_(checked_scale(lighting_scale)),
      gbuffer_(ctx, TransparentGeometryDesc{"transparency.inferred.gbuffer",
                                            {ShaderId::inferred_gbuffer_plain_frag,
                                             ShaderId::inferred_gbuffer_atmosphere_frag,
                                             ShaderId::inferred_gbuffer_atmosphere_fast_frag},
                                            {k_gbuffer_formats.begin(), k_gbuffer_formats.end()},
                                            {},
                                            {},
                                            true}),
      material_(ctx, TransparentGeometryDesc{"transparency.inferred.material",
                                             {ShaderId::inferred_material_plain_frag,
                                              ShaderId::inferred_material_atmosphere_frag,
                                              ShaderId::inferred_material_atmosphere_fast_frag},
                                             {k_radiance_format},
                                             {core::blend_premultiplied_over()},
                                             material_bindings()}),
      depth_layout_(ctx, "transparency.inferred.depth",
                    {{INFERRED_DEPTH_BINDING_OPAQUE_DEPTH, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, k_fragment}},
                    sizeof(glm::uvec4), k_fragment),
      plain_layout_(ctx, "transparency.inferred.lighting.plain", lighting_bindings(false)),
      atmosphere_layout_(ctx, "transparency.inferred.lighting.atmosphere", lighting_bindings(true)),
      depth_(fullscreen_pipeline(ctx, depth_layout_, "transparency.inferred.depth", ShaderId::inferred_depth_frag, {},
                                 true)),
      plain_(fullscreen_pipeline(ctx, plain_layout_, "transparency.inferred.lighting.plain",
                                 ShaderId::inferred_lighting_plain_frag, {k_lighting_format, k_lighting_format},
                                 false)),
      atmosphere_(fullscreen_pipeline(ctx, atmosphere_layout_, "transparency.inferred.lighting.atmosphere",
                                      ShaderId::inferred_lighting_atmosphere_frag,
                                      {k_lighting_format, k_lighting_format}, false)),
      nearest_(nearest_clamp_sampler(ctx)),
      counters_(ctx, INFERRED_COUNTER_COUNT * INFERRED_COUNTER_LANES * sizeof(uint32_t),
                VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, core::MemoryUsage::Readback,
                "inferred.counters") {
  stats_.technique = technique_name(Transparency::Inferred);
}

std::vector<uint32_t> InferredTransparency::stipple_slots(const DrawList& draws, const glm::vec3& camera_position) {
  const std::vector<uint32_t> order = back_to_front_order(draws, camera_position);
  std::vector<uint32_t> slots(draws.items.size());
  for (uint32_t rank = 0; rank < order.size(); ++rank) slots[order[rank]] = rank % INFERRED_SLOTS;
  return slots;
}

rg::ImageHandle InferredTransparency::add(rg::RenderGraph& graph, const TransparencyInputs& in) {
  const uint32_t lw = lighting_size(in.width), lh = lighting_size(in.height);
  const auto image = [&](VkFormat f) { return rg::ImageDesc{lw, lh, 1, 1, 1, f}; };
  image_bytes_ =
      uint64_t(lw) * lh *
      (core::format_texel_size(GbufferNode::k_depth_format) + 2 * core::format_texel_size(k_lighting_format));
  for (VkFormat f : k_gbuffer_formats) image_bytes_ += uint64_t(lw) * lh * core::format_texel_size(f);
  const rg::BufferHandle counters =
      rg::import_buffer(graph, counters_, k_ready, k_host_read);

  struct Clear {
    rg::BufferHandle counters;
  };
  const Clear& clear = graph.add_pass<Clear>(
      "transparency.inferred.clear", rg::PassType::Transfer,
      [&](rg::PassBuilder& b, Clear& d) { d.counters = b.write(counters, rg::Access::TransferDst); },
      [](const Clear& d, rg::PassContext& pc) {
        vkCmdFillBuffer(pc.cmd(), pc.buffer(d.counters).handle(), 0, VK_WHOLE_SIZE, 0u);
      });

  struct Depth {
    rg::ImageHandle opaque, depth;
    uint32_t width = 0, height = 0;
  };
  const Depth& depth = graph.add_pass<Depth>(
      "transparency.inferred.depth", rg::PassType::Graphics,
      [&](rg::PassBuilder& b, Depth& d) {
        d.width = lw;
        d.height = lh;
        d.opaque = b.read(in.depth, rg::Access::Sampled, rg::Stage::Fragment);
        d.depth = b.write(b.create_image("inferred.depth", image(GbufferNode::k_depth_format)),
                          rg::Access::DepthAttachmentWrite);
      },
      [this](const Depth& d, rg::PassContext& pc) {
        VkCommandBuffer cmd = pc.cmd();
        VkRenderingAttachmentInfo target{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        target.imageView = pc.image(d.depth).view();
        target.imageLayout = pc.layout(d.depth);
        target.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;  // every texel is written
        target.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
        rendering.renderArea = {{0, 0}, {d.width, d.height}};
        rendering.layerCount = 1;
        rendering.pDepthAttachment = &target;
        vkCmdBeginRendering(cmd, &rendering);
        set_viewport(cmd, d.width, d.height);
        vkCmdSetCullMode(cmd, VK_CULL_MODE_NONE);
        vkCmdSetFrontFace(cmd, VK_FRONT_FACE_COUNTER_CLOCKWISE);
        depth_.bind(cmd);
        core::DescriptorWriter(depth_layout_)
            .image(INFERRED_DEPTH_BINDING_OPAQUE_DEPTH, pc.image(d.opaque).view(), pc.layout(d.opaque),
                   nearest_.handle())
            .push(pc.context(), cmd, VK_PIPELINE_BIND_POINT_GRAPHICS);
        const glm::uvec4 size(d.width, d.height, 0, 0);
        vkCmdPushConstants(cmd, depth_layout_.handle(), k_fragment, 0, sizeof(size), &size);
        vkCmdDraw(cmd, 3, 1, 0, 0);
        vkCmdEndRendering(cmd);
      });

  struct Gbuffer {
    TransparencyInputs in;
    std::vector<uint32_t> order, slots;
    std::array<rg::ImageHandle, 5> targets;
  };
  const Gbuffer& gbuffer = graph.add_pass<Gbuffer>(
      "transparency.inferred.gbuffer", rg::PassType::Graphics,
      [&](rg::PassBuilder& b, Gbuffer& d) {
        TransparencyInputs low = in;
        low.depth = depth.depth;
        low.width = lw;
        low.height = lh;
        d.in = gbuffer_.declare(b, low);
        d.order = back_to_front_order(*in.draws, in.camera_position);
        d.slots = stipple_slots(*in.draws, in.camera_position);
        for (size_t i = 0; i < d.targets.size(); ++i)
          d.targets[i] = b.write(b.create_image(k_gbuffer_names[i], image(k_gbuffer_formats[i])),
                                 rg::Access::ColorAttachmentWrite);
      },
      [this](const Gbuffer& d, rg::PassContext& pc) {
        std::array<VkRenderingAttachmentInfo, 5> colors;
        for (size_t i = 0; i < colors.size(); ++i)
          colors[i] = color_attachment(pc.image(d.targets[i]).view(), true, {});  // zero: dsf id 0 is empty
        gbuffer_.draw(pc, d.in, colors, d.order, {}, d.slots);
      });

  struct Lighting {
    TransparencyInputs in;
    std::array<rg::ImageHandle, 5> targets;
    rg::ImageHandle depth, intercept, slope;
  };
  const Lighting& lighting = graph.add_pass<Lighting>(
      "transparency.inferred.lighting", rg::PassType::Graphics,
      [&](rg::PassBuilder& b, Lighting& d) {
        d.in = in;
        d.in.width = lw;
        d.in.height = lh;
        d.in.camera = b.read(in.camera, rg::Access::UniformBuffer, rg::Stage::Fragment);
        d.in.lighting = in.lighting.read(b, k_lighting_inputs, rg::Stage::Fragment);
        for (size_t i = 0; i < d.targets.size(); ++i)
          d.targets[i] = b.read(gbuffer.targets[i], rg::Access::Sampled, rg::Stage::Fragment);
        d.depth = b.read(gbuffer.in.depth, rg::Access::Sampled, rg::Stage::Fragment);
        d.intercept = b.write(b.create_image("inferred.intercept", image(k_lighting_format)),
                              rg::Access::ColorAttachmentWrite);
        d.slope = b.write(b.create_image("inferred.slope", image(k_lighting_format)), rg::Access::ColorAttachmentWrite);
      },
      [this](const Lighting& d, rg::PassContext& pc) {
        VkCommandBuffer cmd = pc.cmd();
        std::array colors{color_attachment(pc.image(d.intercept).view(), false),
                          color_attachment(pc.image(d.slope).view(), false)};
        begin_fullscreen(cmd, colors, d.in.width, d.in.height);
        const core::PipelineLayout& layout = d.in.lighting.atmosphere ? atmosphere_layout_ : plain_layout_;
        (d.in.lighting.atmosphere ? atmosphere_ : plain_).bind(cmd);
        core::DescriptorWriter writer(layout);
        writer.buffer(INFERRED_LIGHTING_BINDING_CAMERA, pc.buffer(d.in.camera).handle());
        const auto sampled = [&](uint32_t binding, rg::ImageHandle h, VkSampler sampler) {
          writer.image(binding, pc.image(h).view(), pc.layout(h), sampler);
        };
        for (uint32_t i = 0; i < d.targets.size(); ++i) sampled(k_gbuffer_bindings[i], d.targets[i], nearest_.handle());
        sampled(INFERRED_LIGHTING_BINDING_DEPTH, d.depth, nearest_.handle());
        d.in.lighting.write(writer, pc, k_lighting_inputs);
        writer.push(pc.context(), cmd, VK_PIPELINE_BIND_POINT_GRAPHICS);
        vkCmdDraw(cmd, 3, 1, 0, 0);
        vkCmdEndRendering(cmd);
      });

  struct Material {
    TransparencyInputs in;
    std::vector<uint32_t> order, slots;
    rg::ImageHandle intercept, slope, dsf;
    rg::BufferHandle counters;
  };
  const Material& material = graph.add_pass<Material>(
      "transparency.inferred.material", rg::PassType::Graphics,
      [&](rg::PassBuilder& b, Material& d) {
        d.in = material_.declare(b, in);
        d.in.radiance = b.write(in.radiance, rg::Access::ColorAttachmentBlend);
        d.order = back_to_front_order(*in.draws, in.camera_position);
        d.slots = stipple_slots(*in.draws, in.camera_position);
        d.intercept = b.read(lighting.intercept, rg::Access::Sampled, rg::Stage::Fragment);
        d.slope = b.read(lighting.slope, rg::Access::Sampled, rg::Stage::Fragment);
        d.dsf = b.read(gbuffer.targets[k_dsf], rg::Access::Sampled, rg::Stage::Fragment);
        d.counters = b.write(clear.counters, rg::Access::StorageBufferWrite, rg::Stage::Fragment);
      },
      [this](const Material& d, rg::PassContext& pc) {
        std::array colors{blend_attachment(pc.image(d.in.radiance).view())};
        material_.draw(
            pc, d.in, colors, d.order,
            [&](core::DescriptorWriter& w) {
              w.image(INFERRED_MATERIAL_BINDING_INTERCEPT, pc.image(d.intercept).view(), pc.layout(d.intercept),
                      nearest_.handle())
                  .image(INFERRED_MATERIAL_BINDING_SLOPE, pc.image(d.slope).view(), pc.layout(d.slope),
                         nearest_.handle())
                  .image(INFERRED_MATERIAL_BINDING_DSF, pc.image(d.dsf).view(), pc.layout(d.dsf), nearest_.handle())
                  .buffer(INFERRED_MATERIAL_BINDING_COUNTERS, pc.buffer(d.counters).handle());
            },
            d.slots);
      });
  return material.in.radiance;
}


bool InferredTransparency::after_frame() {
  uint32_t lanes[INFERRED_COUNTER_COUNT * INFERRED_COUNTER_LANES];
  std::memcpy(lanes, counters_.mapped(), sizeof(lanes));
  const auto total = [&](uint32_t counter) {
    uint64_t sum = 0;
    for (uint32_t lane = 0; lane < INFERRED_COUNTER_LANES; ++lane) sum += lanes[counter * INFERRED_COUNTER_LANES + lane];
    return sum;
  };
  stats_.fragments = total(INFERRED_COUNTER_FRAGMENTS);
  stats_.lost = total(INFERRED_COUNTER_LOST);
  stats_.figures["borrowed"] = double(total(INFERRED_COUNTER_BORROWED));
  stats_.memory_bytes = image_bytes_ + counters_.size();
  return false;  // nothing to grow: the slots are the technique's documented limit
}

std::string InferredTransparency::summary() const {
  const TransparencyStats& t = stats_;
  char line[256];
  std::snprintf(line, sizeof line,
                "%llu fragments, %llu lost (stipple slot taken by a nearer layer), %llu lit from the wider DSF "
                "window, %.1f MiB",
                (unsigned long long)t.fragments, (unsigned long long)t.lost, (unsigned long long)t.figure("borrowed"),
                double(t.memory_bytes) / (1024.0 * 1024.0));
  return line;
}

}  // namespace skyglass::passes
