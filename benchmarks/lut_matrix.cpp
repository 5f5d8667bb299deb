#include "benchmarks/lut_matrix.hpp"

#include "benchmarks/bench_common.hpp"
#include "engine/core/context.hpp"
#include "passes/atmosphere/atmosphere_luts.hpp"
#include "passes/atmosphere/lut_readback.hpp"
#include "passes/atmosphere/sky_query_node.hpp"
#include "rendergraph/executor/executor.hpp"

#include <algorithm>

namespace skyglass::bench {

namespace atmo = skyglass::atmosphere;
namespace pa = skyglass::passes::atmosphere;

bool LutMatrix::parse_flag(const std::string& flag, const std::function<const std::string&()>& value) {
  if (flag == "--orders") orders = split(value());
  else if (flag == "--sizes") sizes = split(value());
  else if (flag == "--formats") formats = split(value());
  else if (flag == "--presets") presets = split(value());
  else if (flag == "--wavelengths") wavelengths = split(value());
  else if (flag == "--epsilon") epsilon = to_positive(flag, value());
  else if (flag == "--base") {
    const std::vector<std::string> v = split(value());
    if (v.size() != 4) throw UsageError("--base expects R,MU,MU_S,NU");
    base = {to_uint(flag, v[0]), to_uint(flag, v[1]), to_uint(flag, v[2]), to_uint(flag, v[3])};
  } else {
    return false;
  }
  return true;
}

void LutMatrix::check() const {
  check_values("--orders", orders, {"adaptive", "preset"}, true);
  check_values("--sizes", sizes, {"half", "default", "double"}, false);
  check_values("--formats", formats, {"fp16", "fp32"}, false);
  check_values("--presets", presets, {"default", "fast"}, false);
  for (const std::string& w : wavelengths) to_uint("--wavelengths", w);
}

std::string LutMatrix::usage() {
  return "  --orders   comma list of order counts, 'adaptive' and/or 'preset' (the preset's own count)\n"
         "  --sizes    half,default,double: every table axis x0.5 / x1 / x2\n"
         "  --formats  fp16,fp32: scattering table precision\n"
         "  --presets  default,fast: LutSettings{} or LutSettings::fast()\n"
         "  --wavelengths comma list of LutSettings::wavelengths (3, or 6..30 in steps of 3; default 3);\n"
         "             adaptive orders run with 3 only (other combinations are skipped)\n"
         "  --base     the 'default' scattering size R,MU,MU_S,NU (default 32,128,32,8)\n"
         "  --epsilon  adaptive orders threshold (default 0.01)\n";
}

atmo::LutSettings lut_settings_for(const LutMatrix& m, const std::string& preset, const std::string& size,
                                   const std::string& format, const std::string& orders,
                                   const std::string& wavelengths) {
  atmo::LutSettings s = preset == "fast" ? atmo::LutSettings::fast() : atmo::LutSettings{};
  const atmo::ScatteringSize preset_density = atmo::resolved_density_size(s);
  const atmo::ScatteringSize preset_scattering = s.scattering;
  s.scattering = m.base;
  // A preset's density grid keeps its ratio to the scattering grid.
  if (!(s.density == atmo::ScatteringSize{0, 0, 0, 0}))
    s.density = {std::max(2u, m.base.r * preset_density.r / preset_scattering.r),
                 std::max(4u, m.base.mu * preset_density.mu / preset_scattering.mu / 2 * 2),
                 std::max(2u, m.base.mu_s * preset_density.mu_s / preset_scattering.mu_s),
                 std::max(2u, m.base.nu * preset_density.nu / preset_scattering.nu)};
  const auto scale = [&](uint32_t v, uint32_t min, bool even) {
    uint32_t x = size == "half" ? v / 2 : size == "double" ? v * 2 : v;
    if (even) x = x / 2 * 2;
    return std::max(x, min);
  };
  const auto scale4 = [&](atmo::ScatteringSize& z) {
    if (z.r == 0) return;
    z = {scale(z.r, 2, false), scale(z.mu, 4, true), scale(z.mu_s, 2, false), scale(z.nu, 2, false)};
  };
  scale4(s.scattering);
  scale4(s.density);
  s.transmittance_width = scale(s.transmittance_width, 2, false);
  s.transmittance_height = scale(s.transmittance_height, 2, false);
  s.irradiance_width = scale(s.irradiance_width, 2, false);
  s.irradiance_height = scale(s.irradiance_height, 2, false);
  s.fp32_scattering = format == "fp32";
  s.wavelengths = to_uint("--wavelengths", wavelengths);
  if (orders == "adaptive") {
    s.adaptive = true;
    s.epsilon = m.epsilon;
  } else if (orders != "preset") {
    s.orders = to_uint("--orders", orders);
  }
  atmo::validate(s);
  return s;
}

namespace {
// "atmosphere.band2.single_scattering" -> "atmosphere.single_scattering": the bands
// of LutSettings::wavelengths > 3 add to the same step columns.
std::string step_name(const std::string& pass) {
  const std::string band = "atmosphere.band";
  if (pass.rfind(band, 0) != 0) return pass;
  const size_t dot = pass.find('.', band.size());
  return dot == std::string::npos ? pass : "atmosphere" + pass.substr(dot);
}
}  // namespace

const std::vector<std::pair<std::string, std::string>>& precompute_steps() {
  // Every precompute pass name maps onto one column (orders >= 2 repeat density,
  // indirect irradiance and multiple scattering; their times are summed).
  static const std::vector<std::pair<std::string, std::string>> steps = {
      {"atmosphere.transmittance", "transmittance"},
      {"atmosphere.direct_irradiance", "direct_irradiance"},
      {"atmosphere.single_scattering", "single_scattering"},
      {"atmosphere.scattering_density", "scattering_density"},
      {"atmosphere.indirect_irradiance", "indirect_irradiance"},
      {"atmosphere.multiple_scattering", "multiple_scattering"},
      {"atmosphere.order_contribution", "order_contribution"},
      {"atmosphere.spectral_projection", "spectral_projection"},
  };
  return steps;
}

PrecomputeTiming time_precompute(core::Context& ctx, const atmo::AtmosphereParameters& params,
                                 const atmo::LutSettings& s, const pa::SkyQueryNode* query,
                                 const std::vector<glm::vec4>& queries) {
  pa::AtmosphereLuts luts(ctx);
  luts.configure(params, s);
  rg::Executor executor(ctx);  // fresh: every node runs
  pa::RunRequest request;
  request.time_each_pass = true;
  if (query) {
    request.queries = queries;
    request.mode = pa::QueryMode::SkyView;
  }
  const pa::PrecomputeRun run = pa::run_frame(ctx, executor, luts, query, request);
  PrecomputeTiming t;
  t.orders_used = run.orders;
  t.results = run.results;
  for (const auto& [prefix, column] : precompute_steps()) t.step_ms[column] = 0.0;
  for (const rg::PassTiming& p : run.stats.passes)
    for (const auto& [prefix, column] : precompute_steps())
      if (step_name(p.name).rfind(prefix, 0) == 0) {
        t.step_ms[column] += p.wall_ms;
        t.total_ms += p.wall_ms;
      }
  return t;
}

void warm_up_precompute(core::Context& ctx) {
  for (bool fp32 : {false, true}) {
    atmo::LutSettings s;
    s.transmittance_width = 8, s.transmittance_height = 4, s.irradiance_width = 4, s.irradiance_height = 4;
    s.scattering = {4, 8, 4, 2};
    s.density_directions = 2;
    s.fp32_scattering = fp32;
    s.adaptive = true;
    s.epsilon = 1e-30;
    s.max_orders = 2;
    (void)time_precompute(ctx, atmo::earth(), s);
  }
}

double mib(uint64_t bytes) { return double(bytes) / (1024.0 * 1024.0); }

}  // namespace skyglass::bench
