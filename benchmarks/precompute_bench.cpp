#include "benchmarks/precompute_bench.hpp"

#include "benchmarks/bench_common.hpp"
#include "benchmarks/lut_matrix.hpp"
#include "engine/core/context.hpp"

#include <cstdio>
#include <iostream>

namespace skyglass::bench {
namespace {

namespace atmo = skyglass::atmosphere;

struct Options {
  LutMatrix matrix;
  std::string csv;
};

Options parse(const std::vector<std::string>& args) {
  Options o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(flag + " needs a value");
      return args[++i];
    };
    if (o.matrix.parse_flag(flag, value)) continue;
    if (flag == "--csv") o.csv = value();
    else throw UsageError("unknown option '" + flag + "'");
  }
  o.matrix.check();
  return o;
}

struct Result {
  std::string preset, size, format, orders_requested, wavelengths;
  atmo::LutSettings settings;
  PrecomputeTiming timing;
};

}  // namespace

std::string precompute_usage() {
  return "usage: skyglass-bench precompute [--orders LIST] [--sizes LIST] [--formats LIST] [--presets LIST]\n"
         "                                 [--wavelengths LIST]\n"
         "                                 [--base R,MU,MU_S,NU] [--epsilon EPS] [--csv FILE]\n" +
         LutMatrix::usage() +
         "  (defaults: orders 1,2,4,8,adaptive; sizes half,default,double; formats fp16,fp32; presets default)\n"
         "  --csv FILE one row per case and step (step 'total' included)\n"
         "Run it on an otherwise idle machine; set LP_NUM_THREADS for lavapipe's thread count.\n";
}

int run_precompute(const std::vector<std::string>& args) {
  if (print_usage_if_asked(args, precompute_usage())) return 0;
  const Options o = parse(args);
  const LutMatrix& m = o.matrix;
  // Validate every case before the first (long) one runs.
  std::vector<Result> cases;
  for (const std::string& preset : m.presets)
    for (const std::string& size : m.sizes)
      for (const std::string& format : m.formats)
        for (const std::string& orders : m.orders)
          for (const std::string& wavelengths : m.wavelengths) {
            if (orders == "adaptive" && wavelengths != "3") continue;  // needs 3 wavelengths
            Result r;
            r.preset = preset, r.size = size, r.format = format, r.orders_requested = orders;
            r.wavelengths = wavelengths;
            r.settings = lut_settings_for(m, preset, size, format, orders, wavelengths);
            cases.push_back(r);
          }

  core::Context ctx(quiet_context_options());
  print_header("precompute", ctx,
               {"method: wall clock of each step submitted on its own, fresh executor per case, after a warm-up "
                "that JITs every pipeline; order >= 2 steps are summed over the orders; adaptive epsilon " +
                cell("%g", m.epsilon)});
  warm_up_precompute(ctx);

  // The CSV is long-form (one row per step), so it is written here rather than by ResultTable.
  std::printf("| preset | size | scattering | format | orders | used | transmittance | direct irr. | single | "
              "density | indirect irr. | multiple | contribution | projection | total ms | LUT MiB | wavelengths |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::unique_ptr<std::ofstream> csv;
  if (!o.csv.empty()) {
    csv = std::make_unique<std::ofstream>(o.csv);
    if (!*csv) throw std::runtime_error("cannot write " + o.csv);
    *csv << "preset,size,scattering_r,scattering_mu,scattering_mu_s,scattering_nu,format,orders_requested,"
            "orders_used,step,wall_ms,lut_mib,wavelengths\n";
  }
  for (Result& r : cases) {
    r.timing = time_precompute(ctx, atmo::earth(), r.settings);
    const PrecomputeTiming& t = r.timing;
    const atmo::ScatteringSize& z = r.settings.scattering;
    const double lut_mib = mib(atmo::output_bytes(r.settings));
    std::printf("| %s | %s | %ux%ux%ux%u | %s | %s | %u |", r.preset.c_str(), r.size.c_str(), z.r, z.mu, z.mu_s, z.nu,
                r.format.c_str(), r.orders_requested.c_str(), t.orders_used);
    for (const auto& [prefix, column] : precompute_steps()) std::printf(" %.1f |", t.step_ms.at(column));
    std::printf(" %.1f | %.2f | %s |\n", t.total_ms, lut_mib, r.wavelengths.c_str());
    std::fflush(stdout);
    if (csv) {
      const auto row = [&](const std::string& step, double ms) {
        *csv << r.preset << ',' << r.size << ',' << z.r << ',' << z.mu << ',' << z.mu_s << ',' << z.nu << ','
             << r.format << ',' << r.orders_requested << ',' << t.orders_used << ',' << step << ',' << ms << ','
             << lut_mib << ',' << r.wavelengths << '\n';
      };
      for (const auto& [prefix, column] : precompute_steps()) row(column, t.step_ms.at(column));
      row("total", t.total_ms);
    }
  }
  if (csv && !(*csv << std::flush)) throw std::runtime_error("cannot write " + o.csv);
  return validation_exit_code(ctx);
}

}  // namespace skyglass::bench
