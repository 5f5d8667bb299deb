#include "passes/atmosphere/spectral_projection_node.hpp"

#include "engine/core/buffer.hpp"
#include "engine/core/image.hpp"
#include "rendergraph/executor/pass_context.hpp"
#include "shaders/shader_ids.hpp"
#include "shaders/shared/bindings.hpp"

#include <glm/glm.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace skyglass::passes::atmosphere {
namespace {

// Push constants of atmosphere_spectral_projection.comp and its irradiance twin.
struct ProjectionConstants {
  glm::uvec4 size;  // 4D table size (r, mu, mu_s, nu), or (width, height, 0, 0)
  glm::vec4 weights[3];
  glm::uvec4 flags;  // x: 1 = first band
};
static_assert(sizeof(ProjectionConstants) == 80);

ProjectionConstants constants(const glm::uvec4& size, const std::array<atmo::Rgb, 3>& w, bool first, bool last) {
  ProjectionConstants c{};
  c.size = size;
  for (int ch = 0; ch < 3; ++ch)
    c.weights[ch] = glm::vec4(float(w[size_t(ch)][0]), float(w[size_t(ch)][1]), float(w[size_t(ch)][2]), 0.0f);
  c.flags = glm::uvec4(first ? 1u : 0u, last ? 1u : 0u, 0u, 0u);
  return c;
}

using shaders::ShaderId;

core::ComputePipelineDesc desc(const char* step, const char* format, ShaderId shader) {
  return {std::string("atmosphere.spectral_projection.") + step + "." + format, shaders::name(shader)};
}

// The band's tables and the running sums (accumulate); the finish step also writes the projected tables.
std::vector<NodeBinding> projection_bindings(bool finish) {
  constexpr VkDescriptorType image = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
  std::vector<NodeBinding> b{{ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_BAND_SCATTERING, image},
                             {ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_BAND_SINGLE_MIE, image},
                             {ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_SUM_SCATTERING, image},
                             {ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_SUM_SINGLE_MIE, image}};
  if (finish) {
    b.push_back({ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_SCATTERING, image});
    b.push_back({ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_SINGLE_MIE, image});
  }
  return b;
}

}  // namespace

SpectralProjectionNode::SpectralProjectionNode(core::Context& ctx)
    : accumulate_layout_(make_layout(ctx, "atmosphere.spectral_projection.accumulate", projection_bindings(false),
                                     sizeof(ProjectionConstants))),
      finish_layout_(make_layout(ctx, "atmosphere.spectral_projection.finish", projection_bindings(true),
                                 sizeof(ProjectionConstants))),
      irradiance_layout_(
          make_layout(ctx, "atmosphere.spectral_projection.irradiance",
                      {{ATMOSPHERE_SPECTRAL_IRRADIANCE_BINDING_BAND_IRRADIANCE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                       {ATMOSPHERE_SPECTRAL_IRRADIANCE_BINDING_IRRADIANCE, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}},
                      sizeof(ProjectionConstants))),
      accumulate_fp16_(ctx, accumulate_layout_,
                       desc("accumulate", "fp16", ShaderId::atmosphere_spectral_projection_accumulate_fp16_comp)),
      accumulate_fp32_(ctx, accumulate_layout_,
                       desc("accumulate", "fp32", ShaderId::atmosphere_spectral_projection_accumulate_fp32_comp)),
      finish_fp16_(ctx, finish_layout_,
                   desc("finish", "fp16", ShaderId::atmosphere_spectral_projection_finish_fp16_comp)),
      finish_fp32_(ctx, finish_layout_,
                   desc("finish", "fp32", ShaderId::atmosphere_spectral_projection_finish_fp32_comp)),
      irradiance_(ctx, irradiance_layout_,
                  core::ComputePipelineDesc{"atmosphere.spectral_projection.irradiance",
                                            shaders::name(ShaderId::atmosphere_spectral_projection_irradiance_comp)}) {}

ProjectedTables SpectralProjectionNode::add(rg::RenderGraph& graph, const NodeInputs& in, uint32_t band, bool last,
                                            const BandTables& tables, const ProjectedTables& sum,
                                            uint64_t cache_key) const {
  struct Data {
    rg::BufferHandle uniforms;
    rg::ImageHandle band_scattering, band_single_mie, band_irradiance, sum_scattering, sum_single_mie, scattering,
        single_mie, irradiance;
    atmo::ScatteringSize size;
    uint32_t irradiance_width = 0, irradiance_height = 0;
    std::array<atmo::Rgb, 3> weights;
    bool first = true, last = false, fp32 = false;
  };
  const atmo::LutSettings& s = *in.settings;
  const bool first = band == 0;
  if (first && last) throw std::logic_error("SpectralProjectionNode: needs at least two bands");
  const rg::ImageHandle sum_scattering =
      first ? graph.persistent_image(ProjectionNames::sum_scattering(), table4d(s.scattering, k_fp32))
            : sum.sum_scattering;
  const rg::ImageHandle sum_single_mie =
      first ? graph.persistent_image(ProjectionNames::sum_single_mie(), table4d(s.scattering, k_fp32))
            : sum.sum_single_mie;
  const rg::ImageHandle irradiance =
      first ? graph.persistent_image(PrecomputationNames{}.irradiance(), table2d(s.irradiance_width, s.irradiance_height))
            : sum.irradiance;
  rg::ImageHandle scattering, single_mie;
  if (last) {
    scattering = graph.persistent_image(PrecomputationNames{}.scattering(), table4d(s.scattering, scattering_format(s)));
    single_mie = graph.persistent_image(PrecomputationNames{}.single_mie(), table4d(s.scattering, scattering_format(s)));
  }
  const rg::Access sum_access = first ? rg::Access::StorageImageWrite : rg::Access::StorageImageReadWrite;
  const rg::PersistentId pass_id = ProjectionNames::pass(band);
  const Data& data = graph.add_pass<Data>(
      pass_id.name(), rg::PassType::Compute,
      [&](rg::PassBuilder& b, Data& d) {
        d.uniforms = declare_node_pass(b, in, pass_id, cache_key);
        d.band_scattering = b.read(tables.scattering, rg::Access::StorageImageRead, rg::Stage::Compute);
        d.band_single_mie = b.read(tables.single_mie, rg::Access::StorageImageRead, rg::Stage::Compute);
        d.band_irradiance = b.read(tables.irradiance, rg::Access::StorageImageRead, rg::Stage::Compute);
        // The last band reads the sums and writes the outputs (there are always
        // at least two bands: wavelengths >= 6).
        d.sum_scattering = last ? b.read(sum_scattering, rg::Access::StorageImageRead, rg::Stage::Compute)
                                : b.write(sum_scattering, sum_access, rg::Stage::Compute);
        d.sum_single_mie = last ? b.read(sum_single_mie, rg::Access::StorageImageRead, rg::Stage::Compute)
                                : b.write(sum_single_mie, sum_access, rg::Stage::Compute);
        d.irradiance = b.write(irradiance, sum_access, rg::Stage::Compute);
        if (last) {
          d.scattering = b.write(scattering, rg::Access::StorageImageWrite, rg::Stage::Compute);
          d.single_mie = b.write(single_mie, rg::Access::StorageImageWrite, rg::Stage::Compute);
        }
        d.size = s.scattering;
        d.irradiance_width = s.irradiance_width;
        d.irradiance_height = s.irradiance_height;
        d.weights = tables.weights;
        d.first = first;
        d.last = last;
        d.fp32 = s.fp32_scattering;
      },
      [this](const Data& d, rg::PassContext& pc) {
        const ProjectionConstants c = constants(size4(d.size), d.weights, d.first, d.last);
        const core::PipelineLayout& layout = d.last ? finish_layout_ : accumulate_layout_;
        (d.last ? (d.fp32 ? finish_fp32_ : finish_fp16_) : (d.fp32 ? accumulate_fp32_ : accumulate_fp16_))
            .bind(pc.cmd());
        core::DescriptorWriter w(layout);
        w.buffer(ATMOSPHERE_NODE_BINDING_UNIFORMS, pc.buffer(d.uniforms).handle())
            .image(ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_BAND_SCATTERING, pc.image(d.band_scattering).view(),
                   pc.layout(d.band_scattering))
            .image(ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_BAND_SINGLE_MIE, pc.image(d.band_single_mie).view(),
                   pc.layout(d.band_single_mie))
            .image(ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_SUM_SCATTERING, pc.image(d.sum_scattering).view(),
                   pc.layout(d.sum_scattering))
            .image(ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_SUM_SINGLE_MIE, pc.image(d.sum_single_mie).view(),
                   pc.layout(d.sum_single_mie));
        if (d.last)
          w.image(ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_SCATTERING, pc.image(d.scattering).view(),
                  pc.layout(d.scattering))
              .image(ATMOSPHERE_SPECTRAL_PROJECTION_BINDING_SINGLE_MIE, pc.image(d.single_mie).view(),
                     pc.layout(d.single_mie));
        w.push(pc.context(), pc.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE);
        vkCmdPushConstants(pc.cmd(), layout.handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof c, &c);
        vkCmdDispatch(pc.cmd(), groups(d.size.nu * d.size.mu_s, 8), groups(d.size.mu, 8), d.size.r);

        irradiance_.bind(pc.cmd());
        core::DescriptorWriter(irradiance_layout_)
            .buffer(ATMOSPHERE_NODE_BINDING_UNIFORMS, pc.buffer(d.uniforms).handle())
            .image(ATMOSPHERE_SPECTRAL_IRRADIANCE_BINDING_BAND_IRRADIANCE, pc.image(d.band_irradiance).view(),
                   pc.layout(d.band_irradiance))
            .image(ATMOSPHERE_SPECTRAL_IRRADIANCE_BINDING_IRRADIANCE, pc.image(d.irradiance).view(),
                   pc.layout(d.irradiance))
            .push(pc.context(), pc.cmd(), VK_PIPELINE_BIND_POINT_COMPUTE);
        const ProjectionConstants e =
            constants(glm::uvec4(d.irradiance_width, d.irradiance_height, 0u, 0u), d.weights, d.first, d.last);
        vkCmdPushConstants(pc.cmd(), irradiance_layout_.handle(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof e, &e);
        vkCmdDispatch(pc.cmd(), groups(d.irradiance_width, 8), groups(d.irradiance_height, 8), 1);
      });
  ProjectedTables out;
  out.sum_scattering = data.sum_scattering;
  out.sum_single_mie = data.sum_single_mie;
  out.irradiance = data.irradiance;
  out.scattering = data.scattering;
  out.single_mie = data.single_mie;
  return out;
}

}  // namespace skyglass::passes::atmosphere
