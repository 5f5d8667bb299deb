#include "benchmarks/precompute_bench.hpp"

#include "engine/atmosphere/atmosphere_parameters.hpp"
#include "engine/atmosphere/lut_settings.hpp"
#include "engine/core/context.hpp"
#include "engine/core/validation.hpp"
#include "passes/atmosphere/atmosphere_luts.hpp"
#include "passes/atmosphere/lut_readback.hpp"
#include "rendergraph/executor/executor.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

namespace skyglass::bench {
namespace {

namespace atmo = skyglass::atmosphere;
namespace pa = skyglass::passes::atmosphere;

// The step columns: every precompute pass name maps onto one (orders >= 2 repeat
// density, indirect irradiance and multiple scattering; their times are summed).
const std::vector<std::pair<std::string, std::string>> k_steps = {
    {"atmosphere.transmittance", "transmittance"},
    {"atmosphere.direct_irradiance", "direct_irradiance"},
    {"atmosphere.single_scattering", "single_scattering"},
    {"atmosphere.scattering_density", "scattering_density"},
    {"atmosphere.indirect_irradiance", "indirect_irradiance"},
    {"atmosphere.multiple_scattering", "multiple_scattering"},
    {"atmosphere.order_contribution", "order_contribution"},
};

struct Options {
  std::vector<std::string> orders{"1", "2", "4", "8", "adaptive"};
  std::vector<std::string> sizes{"half", "default", "double"};
  std::vector<std::string> formats{"fp16", "fp32"};
  std::vector<std::string> presets{"default"};
  atmo::ScatteringSize base{32, 128, 32, 8};
  double epsilon = atmo::LutSettings{}.epsilon;
  std::string csv;
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

uint32_t to_uint(const std::string& flag, const std::string& v) {
  uint32_t x = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (ec != std::errc() || end != v.data() + v.size() || x == 0)
    throw UsageError(flag + " expects positive integers, got '" + v + "'");
  return x;
}

void check_values(const std::string& flag, const std::vector<std::string>& values,
                  const std::vector<std::string>& allowed, bool allow_integers) {
  if (values.empty()) throw UsageError(flag + " needs at least one value");
  for (const std::string& v : values) {
    bool ok = false;
    for (const std::string& a : allowed) ok = ok || v == a;
    if (!ok && allow_integers) {
      (void)to_uint(flag, v);
      ok = true;
    }
    if (!ok) throw UsageError(flag + ": unknown value '" + v + "'");
  }
}

Options parse(const std::vector<std::string>& args) {
  Options o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(flag + " needs a value");
      return args[++i];
    };
    if (flag == "--orders") o.orders = split(value());
    else if (flag == "--sizes") o.sizes = split(value());
    else if (flag == "--formats") o.formats = split(value());
    else if (flag == "--presets") o.presets = split(value());
    else if (flag == "--epsilon") {
      const std::string& v = value();
      char* end = nullptr;
      o.epsilon = std::strtod(v.c_str(), &end);
      if (end != v.c_str() + v.size() || !(o.epsilon > 0.0)) throw UsageError("--epsilon expects a number > 0");
    } else if (flag == "--base") {
      const std::vector<std::string> v = split(value());
      if (v.size() != 4) throw UsageError("--base expects R,MU,MU_S,NU");
      o.base = {to_uint(flag, v[0]), to_uint(flag, v[1]), to_uint(flag, v[2]), to_uint(flag, v[3])};
    } else if (flag == "--csv") o.csv = value();
    else throw UsageError("unknown option '" + flag + "'");
  }
  check_values("--orders", o.orders, {"adaptive", "preset"}, true);
  check_values("--sizes", o.sizes, {"half", "default", "double"}, false);
  check_values("--formats", o.formats, {"fp16", "fp32"}, false);
  check_values("--presets", o.presets, {"default", "fast"}, false);
  return o;
}

// A resolution of the matrix: "default" is the base size (with the default 2D
// tables), "half" and "double" scale every table axis.
atmo::LutSettings settings_for(const Options& o, const std::string& preset, const std::string& size,
                               const std::string& format, const std::string& orders) {
  atmo::LutSettings s = preset == "fast" ? atmo::LutSettings::fast() : atmo::LutSettings{};
  const atmo::ScatteringSize preset_density = atmo::resolved_density_size(s);
  const atmo::ScatteringSize preset_scattering = s.scattering;
  s.scattering = o.base;
  // A preset's density grid keeps its ratio to the scattering grid.
  if (!(s.density == atmo::ScatteringSize{0, 0, 0, 0}))
    s.density = {std::max(2u, o.base.r * preset_density.r / preset_scattering.r),
                 std::max(4u, o.base.mu * preset_density.mu / preset_scattering.mu / 2 * 2),
                 std::max(2u, o.base.mu_s * preset_density.mu_s / preset_scattering.mu_s),
                 std::max(2u, o.base.nu * preset_density.nu / preset_scattering.nu)};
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
  if (orders == "adaptive") {
    s.adaptive = true;
    s.epsilon = o.epsilon;
  } else if (orders != "preset") {
    s.orders = to_uint("--orders", orders);
  }
  atmo::validate(s);
  return s;
}

std::string run_text(const char* command) {
  std::string out;
  if (FILE* p = popen(command, "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

struct Result {
  std::string preset, size, format, orders_requested;
  atmo::LutSettings settings;
  uint32_t orders_used = 0;
  std::map<std::string, double> step_ms;
  double total_ms = 0, wall_ms = 0;
};

Result run_case(core::Context& ctx, const atmo::LutSettings& s) {
  pa::AtmosphereLuts luts(ctx);
  luts.configure(atmo::earth(), s);
  rg::Executor executor(ctx);  // fresh: every node runs
  pa::RunRequest request;
  request.time_each_pass = true;
  const auto t0 = std::chrono::steady_clock::now();
  const pa::PrecomputeRun run = pa::run_frame(ctx, executor, luts, nullptr, request);
  const auto t1 = std::chrono::steady_clock::now();
  Result r;
  r.settings = s;
  r.orders_used = run.orders;
  r.wall_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  for (const auto& [prefix, column] : k_steps) r.step_ms[column] = 0.0;
  for (const rg::PassTiming& p : run.stats.passes)
    for (const auto& [prefix, column] : k_steps)
      if (p.name.rfind(prefix, 0) == 0) {
        r.step_ms[column] += p.wall_ms;
        r.total_ms += p.wall_ms;
      }
  return r;
}

// JIT of every precompute pipeline (both formats, the adaptive measurement)
// before anything is timed: llvmpipe compiles at first dispatch.
void warm_up(core::Context& ctx) {
  for (bool fp32 : {false, true}) {
    atmo::LutSettings s;
    s.transmittance_width = 8, s.transmittance_height = 4, s.irradiance_width = 4, s.irradiance_height = 4;
    s.scattering = {4, 8, 4, 2};
    s.density_directions = 2;
    s.fp32_scattering = fp32;
    s.adaptive = true;
    s.epsilon = 1e-30;
    s.max_orders = 2;
    (void)run_case(ctx, s);
  }
}

double mib(uint64_t bytes) { return double(bytes) / (1024.0 * 1024.0); }

}  // namespace

std::string precompute_usage() {
  return "usage: skyglass-bench precompute [--orders LIST] [--sizes LIST] [--formats LIST] [--presets LIST]\n"
         "                                 [--base R,MU,MU_S,NU] [--epsilon EPS] [--csv FILE]\n"
         "  --orders   comma list of order counts, 'adaptive' and/or 'preset' (the preset's own count)\n"
         "             (default 1,2,4,8,adaptive)\n"
         "  --sizes    half,default,double (default all three): every table axis x0.5 / x1 / x2\n"
         "  --formats  fp16,fp32 (default both): scattering table precision\n"
         "  --presets  default,fast (default: default): LutSettings{} or LutSettings::fast()\n"
         "  --base     the 'default' scattering size (default 32,128,32,8)\n"
         "  --epsilon  adaptive orders threshold (default 0.01)\n"
         "  --csv FILE one row per case and step (step 'total' included)\n"
         "Run it on an otherwise idle machine; set LP_NUM_THREADS for lavapipe's thread count.\n";
}

int run_precompute(const std::vector<std::string>& args) {
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") {
      std::cout << precompute_usage();
      return 0;
    }
  const Options o = parse(args);
  // Validate every case before the first (long) one runs.
  std::vector<Result> cases;
  for (const std::string& preset : o.presets)
    for (const std::string& size : o.sizes)
      for (const std::string& format : o.formats)
        for (const std::string& orders : o.orders) {
          Result r;
          r.preset = preset, r.size = size, r.format = format, r.orders_requested = orders;
          r.settings = settings_for(o, preset, size, format, orders);
          cases.push_back(r);
        }

  core::ContextOptions context_options = core::ContextOptions::from_environment();
  context_options.verbose = false;
  core::Context ctx(context_options);
  const core::DeviceInfo& info = ctx.info();
  const std::string commit =
      run_text("git -C \"" SKYGLASS_SOURCE_DIR "\" describe --always --dirty --abbrev=12 2>/dev/null");
  const char* threads = std::getenv("LP_NUM_THREADS");
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  std::printf("# skyglass-bench precompute\n\n");
  std::printf("- device: %s\n- driver: %s %s (Vulkan %s)\n- commit: %s\n- date: %s\n- LP_NUM_THREADS: %s\n",
              info.name.c_str(), info.driver_name.c_str(), info.driver_info.c_str(), info.api_version.c_str(),
              commit.empty() ? "unknown" : commit.c_str(), date, threads ? threads : "unset");
  std::printf("- validation: %s\n", ctx.options().validation ? "ON (timings are not representative)" : "off");
  std::printf("- method: wall clock of each step submitted on its own, fresh executor per case, after a warm-up\n");
  std::printf("  that JITs every pipeline; order >= 2 steps are summed over the orders; adaptive epsilon %g\n\n",
              o.epsilon);
  std::fflush(stdout);
  warm_up(ctx);

  std::printf("| preset | size | scattering | format | orders | used | transmittance | direct irr. | single | "
              "density | indirect irr. | multiple | contribution | total ms | LUT MiB |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::unique_ptr<std::ofstream> csv;
  if (!o.csv.empty()) {
    csv = std::make_unique<std::ofstream>(o.csv);
    if (!*csv) throw std::runtime_error("cannot write " + o.csv);
    *csv << "preset,size,scattering_r,scattering_mu,scattering_mu_s,scattering_nu,format,orders_requested,"
            "orders_used,step,wall_ms,lut_mib\n";
  }
  for (Result& c : cases) {
    Result r = run_case(ctx, c.settings);
    r.preset = c.preset, r.size = c.size, r.format = c.format, r.orders_requested = c.orders_requested;
    const atmo::ScatteringSize& z = r.settings.scattering;
    const double lut_mib = mib(atmo::output_bytes(r.settings));
    std::printf("| %s | %s | %ux%ux%ux%u | %s | %s | %u |", r.preset.c_str(), r.size.c_str(), z.r, z.mu, z.mu_s, z.nu,
                r.format.c_str(), r.orders_requested.c_str(), r.orders_used);
    for (const auto& [prefix, column] : k_steps) std::printf(" %.1f |", r.step_ms[column]);
    std::printf(" %.1f | %.2f |\n", r.total_ms, lut_mib);
    std::fflush(stdout);
    if (csv) {
      const auto row = [&](const std::string& step, double ms) {
        *csv << r.preset << ',' << r.size << ',' << z.r << ',' << z.mu << ',' << z.mu_s << ',' << z.nu << ','
             << r.format << ',' << r.orders_requested << ',' << r.orders_used << ',' << step << ',' << ms << ','
             << lut_mib << '\n';
      };
      for (const auto& [prefix, column] : k_steps) row(column, r.step_ms[column]);
      row("total", r.total_ms);
    }
  }
  if (csv && !(*csv << std::flush)) throw std::runtime_error("cannot write " + o.csv);
  if (ctx.options().validation &&
      (ctx.validation().error_count() > 0 || ctx.validation().warning_count() > 0)) {
    std::cerr << "skyglass-bench: the validation layer reported " << ctx.validation().error_count() << " error(s) and "
              << ctx.validation().warning_count() << " warning(s)\n";
    return 3;
  }
  return 0;
}

}  // namespace skyglass::bench
