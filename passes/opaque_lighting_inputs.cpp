#include "passes/opaque_lighting_inputs.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shared/bindings.hpp"

namespace skyglass::passes {

std::vector<core::DescriptorBinding> opaque_lighting_bindings(const LightingLayout& environment) {
  constexpr VkShaderStageFlags fs = VK_SHADER_STAGE_FRAGMENT_BIT;
  constexpr VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  std::vector<core::DescriptorBinding> b{{OPAQUE_LIGHTING_BINDING_CAMERA, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, fs},
                                         {OPAQUE_LIGHTING_BINDING_ALBEDO, sampled, fs},
                                         {OPAQUE_LIGHTING_BINDING_NORMAL, sampled, fs},
                                         {OPAQUE_LIGHTING_BINDING_MATERIAL, sampled, fs},
                                         {OPAQUE_LIGHTING_BINDING_DEPTH, sampled, fs},
                                         {OPAQUE_LIGHTING_BINDING_EMISSIVE, sampled, fs}};
  const std::vector<core::DescriptorBinding> env = environment.bindings(fs);
  b.insert(b.end(), env.begin(), env.end());
  return b;
}

OpaqueLightingInputs read_opaque_lighting_inputs(rg::PassBuilder& b, rg::BufferHandle camera,
                                                 const GbufferOutputs& gbuffer) {
  const auto sampled = [&](rg::ImageHandle h) { return b.read(h, rg::Access::Sampled, rg::Stage::Fragment); };
  OpaqueLightingInputs in;
  in.camera = b.read(camera, rg::Access::UniformBuffer, rg::Stage::Fragment);
  in.gbuffer.albedo = sampled(gbuffer.albedo);
  in.gbuffer.normal = sampled(gbuffer.normal);
  in.gbuffer.material = sampled(gbuffer.material);
  in.gbuffer.depth = sampled(gbuffer.depth);
  in.gbuffer.emissive = sampled(gbuffer.emissive);
  return in;
}

void write_opaque_lighting_inputs(core::DescriptorWriter& writer, const rg::PassContext& pc,
                                  const OpaqueLightingInputs& in, VkSampler nearest) {
  const auto image = [&](uint32_t binding, rg::ImageHandle h) {
    writer.image(binding, pc.image(h).view(), pc.layout(h), nearest);
  };
  writer.buffer(OPAQUE_LIGHTING_BINDING_CAMERA, pc.buffer(in.camera).handle());
  image(OPAQUE_LIGHTING_BINDING_ALBEDO, in.gbuffer.albedo);
  image(OPAQUE_LIGHTING_BINDING_NORMAL, in.gbuffer.normal);
  image(OPAQUE_LIGHTING_BINDING_MATERIAL, in.gbuffer.material);
  image(OPAQUE_LIGHTING_BINDING_DEPTH, in.gbuffer.depth);
  image(OPAQUE_LIGHTING_BINDING_EMISSIVE, in.gbuffer.emissive);
}

}  // namespace skyglass::passes
