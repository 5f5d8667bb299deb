#include "passes/transparency/forward_transparency.hpp"

#include "engine/core/image.hpp"
#include "passes/plain_lighting_node.hpp"
#include "passes/render_target.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shader_ids.hpp"

#include <algorithm>
#include <array>

namespace skyglass::passes {

std::vector<uint32_t> back_to_front_order(const DrawList& draws, const glm::vec3& camera_position) {
  std::vector<uint32_t> order = scene_order(draws);
  std::vector<float> distance(order.size());
  for (uint32_t i : order) distance[i] = glm::length(draws.items[i].world_center - camera_position);
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return distance[a] > distance[b]; });
  return order;
}

ForwardTransparency::ForwardTransparency(core::Context& ctx)
    : geometry_(ctx, TransparentGeometryDesc{"transparency.forward",
                                             {shaders::ShaderId::transparent_forward_plain_frag,
                                              shaders::ShaderId::transparent_forward_atmosphere_frag,
                                              shaders::ShaderId::transparent_forward_atmosphere_fast_frag},
                                             {k_radiance_format},
                                             {core::blend_premultiplied_over()},
                                             {}}) {
  stats_.technique = technique_name(Transparency::Forward);
}

rg::ImageHandle ForwardTransparency::add(rg::RenderGraph& graph, const TransparencyInputs& in) {
  struct Data {
    TransparencyInputs in;
    std::vector<uint32_t> order;
  };
  const Data& data = graph.add_pass<Data>(
      "transparency.forward", rg::PassType::Graphics,
      [&](rg::PassBuilder& b, Data& d) {
        d.in = geometry_.declare(b, in);
        d.in.radiance = b.write(in.radiance, rg::Access::ColorAttachmentBlend);
        d.order = back_to_front_order(*in.draws, in.camera_position);
      },
      [this](const Data& d, rg::PassContext& pc) {
        std::array colors{blend_attachment(pc.image(d.in.radiance).view())};
        geometry_.draw(pc, d.in, colors, d.order, {});
      });
  return data.in.radiance;
}

}  // namespace skyglass::passes
