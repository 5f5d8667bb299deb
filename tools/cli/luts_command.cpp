#include "tools/cli/luts_command.hpp"

#include "engine/core/context.hpp"
#include "engine/core/validation.hpp"
#include "engine/io/exr.hpp"
#include "engine/io/io_error.hpp"
#include "passes/atmosphere/atmosphere_luts.hpp"
#include "passes/atmosphere/lut_readback.hpp"
#include "passes/atmosphere/sky_query_node.hpp"
#include "rendergraph/executor/executor.hpp"

#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <string>

namespace skyglass::cli {
namespace {

namespace pa = passes::atmosphere;

// A 3D table (x, y, z) as a 2D image of x columns and y * z rows: slice z is the
// band of rows [z * y, (z + 1) * y). The host tables are already in that order
// (x fastest, then y, then z), so the bytes need no shuffling.
void write_table(const std::filesystem::path& path, const pa::HostTable& t, const std::string& layout,
                 const std::string& units) {
  const std::map<std::string, std::string> attributes = {{"skyglassLutLayout", layout}, {"skyglassLutUnits", units}};
  io::write_exr(path, t.width, t.height * t.depth, t.rgba, {}, attributes);
}

}  // namespace

int run_luts_command(const std::filesystem::path& out_dir, const atmosphere::AtmosphereParameters& params,
                     const atmosphere::LutSettings& settings, const pa::LutCacheOptions& cache_options) {
  atmosphere::validate(settings);  // before anything touches the disk
  const bool write_exr = !out_dir.empty();
  std::error_code ec;
  if (write_exr) std::filesystem::create_directories(out_dir, ec);
  if (write_exr && (ec || !std::filesystem::is_directory(out_dir)))
    throw io::IoError("cannot create the output folder " + out_dir.string() + ": " + ec.message());
  core::Context ctx(core::ContextOptions::from_environment());
  pa::AtmosphereLuts luts(ctx);
  luts.configure(params, settings);
  pa::SkyQueryNode query_node(ctx);
  rg::Executor executor(ctx);
  std::unique_ptr<pa::LutCache> cache;
  if (!cache_options.directory.empty()) cache = std::make_unique<pa::LutCache>(ctx, cache_options);
  pa::RunRequest request;
  request.read_tables = write_exr;
  request.time_each_pass = true;  // one submit per step: its wall clock is its time
  request.cache = cache.get();
  const pa::PrecomputeRun run = pa::run_frame(ctx, executor, luts, &query_node, request);
  if (cache) {
    const auto list = [](const std::vector<std::string>& names) {
      std::string s;
      for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
      return s.empty() ? std::string("none") : s;
    };
    std::cerr << "skyglass: LUT cache " << cache_options.directory.string() << ": restored " << list(run.restored)
              << "; wrote " << list(run.stored) << (run.orders_from_cache ? "; adaptive order count from the cache" : "")
              << "\n";
  }

  const atmosphere::ScatteringSize& z = settings.scattering;
  const std::string n = [&] {
    char b[160];
    std::snprintf(b, sizeof b, "r %u, mu %u (ground half %u, sky half %u), mu_s %u, nu %u", z.r, z.mu, z.mu / 2,
                  z.mu / 2, z.mu_s, z.nu);
    return std::string(b);
  }();
  const std::string layout4d =
      "4D (r, mu, mu_s, nu) packed as 2D: column = nu_index * N_mu_s + mu_s_index, row = r_index * N_mu + mu_index; " +
      n + "; parameterization in shaders/atmosphere/parameterization.glsl, docs/atmosphere-luts.md";
  if (write_exr) {
  const pa::HostLuts& t = *run.tables;
  write_table(out_dir / "transmittance.exr", t.transmittance,
              "2D: column = mu (distance-to-top mapping, sky rays only), row = r (rho / H)",
              "RGB: optical depth to the top of the atmosphere (transmittance = exp(-value)) at 680/550/440 nm; A: 1");
  write_table(out_dir / "scattering.exr", t.scattering, layout4d,
              "RGB: single Rayleigh + multiple scattering / Rayleigh phase, W m^-2 nm^-1 (multiply by the phase "
              "function in sr^-1 to get W m^-2 sr^-1 nm^-1) at 680/550/440 nm; ground rays (first half of each "
              "slice's mu rows) divided by d / (1 + d / 1 km), sky rays by d / 100 km, d the ray's length (the EXR holds "
              "the decoded values; the GPU table holds the sky rows' natural logarithm); A: 1");
  write_table(out_dir / "single_mie.exr", t.single_mie, layout4d,
              "RGB: single Mie scattering without phase, W m^-2 nm^-1 (multiply by the Cornette-Shanks phase); "
              "every ray divided by its length function, as scattering, and sky rays also by the Mie density "
              "exp(-h / H_M) at the ray's lowest point, h its altitude (decoded, as scattering); A: 1");
  write_table(out_dir / "irradiance.exr", t.irradiance,
              "2D: column = (mu_s + 1) / 2, row = (r - bottom) / (top - bottom)",
              "RGB: sky (indirect, orders 2..N) irradiance on a horizontal surface, W m^-2 nm^-1; A: 1");
  }

  // Per-step wall clock: every atmosphere node that ran (the readback is not a step).
  double total = 0.0;
  std::printf("atmosphere precompute: %s\n  orders used: %u%s\n", atmosphere::describe(settings).c_str(), run.orders,
              settings.adaptive ? " (adaptive)" : "");
  for (size_t k = 0; k < run.order_contributions.size(); ++k)
    std::printf("  order %zu: largest relative contribution %.3e\n", k + 2, run.order_contributions[k]);
  std::printf("  %-40s %10s\n", "step", "wall ms");
  for (const rg::PassTiming& p : run.stats.passes) {
    if (p.name == "atmosphere.readback") continue;
    std::printf("  %-40s %10.1f\n", p.name.c_str(), p.wall_ms);
    total += p.wall_ms;
  }
  std::printf("  %-40s %10.1f\n", "total", total);
  std::printf("  tables %.2f MiB (renderer) + %.2f MiB (cached intermediates)\n",
              double(atmosphere::output_bytes(settings)) / (1024.0 * 1024.0),
              double(atmosphere::intermediate_bytes(settings)) / (1024.0 * 1024.0));
  if (write_exr)
    std::cerr << "skyglass: wrote transmittance.exr, scattering.exr, single_mie.exr, irradiance.exr to "
              << out_dir.string() << "\n";
  ctx.save_pipeline_cache();
  if (ctx.options().validation && (ctx.validation().error_count() > 0 || ctx.validation().warning_count() > 0)) {
    std::cerr << "skyglass: the validation layer reported " << ctx.validation().error_count() << " error(s) and "
              << ctx.validation().warning_count() << " warning(s)\n";
    return 3;
  }
  return 0;
}

}  // namespace skyglass::cli
