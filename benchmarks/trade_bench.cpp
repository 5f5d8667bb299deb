#include "benchmarks/trade_bench.hpp"

#include "benchmarks/bench_common.hpp"
#include "benchmarks/bench_scenes.hpp"
#include "benchmarks/image_metrics.hpp"
#include "benchmarks/lut_matrix.hpp"
#include "engine/api/frame_request.hpp"
#include "engine/core/context.hpp"
#include "passes/atmosphere/sky_query_node.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace skyglass::bench {
namespace {

namespace atmo = skyglass::atmosphere;

struct Options {
  SceneSweep sweep;
  LutMatrix matrix;
  uint32_t pass_frames = 3;
};

Options parse(const std::vector<std::string>& args) {
  Options o;
  o.sweep.width = 640, o.sweep.height = 360;
  o.sweep.scenes = {"village"};
  o.sweep.views = {"overview", "street_north"};
  o.sweep.techniques = {"linked-list"};
  o.sweep.sky_paths = bench::sky_paths();  // the trade table compares the full and the fast sky path
  o.matrix.orders = {"1", "2", "4"};
  o.matrix.sizes = {"half", "default"};
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(flag + " needs a value");
      return args[++i];
    };
    if (flag == "--scene") {
      o.sweep.scenes = {value()};
      continue;
    }
    if (flag == "--scenes" || flag == "--techniques") throw UsageError(flag + ": trade uses one --scene");
    if (o.sweep.parse_flag(flag, value) || o.matrix.parse_flag(flag, value)) continue;
    if (flag == "--pass-frames") o.pass_frames = to_uint(flag, value());
    else throw UsageError("unknown option '" + flag + "'");
  }
  o.sweep.check();
  o.matrix.check();
  // Its errors are against the finest 3-wavelength tables, which more wavelengths
  // are not an approximation of (docs/atmosphere-luts.md, "More wavelengths").
  if (o.matrix.wavelengths != std::vector<std::string>{"3"})
    throw UsageError("trade: --wavelengths is not swept here (errors are against 3-wavelength tables); "
                     "time it with `skyglass-bench precompute --wavelengths LIST`");
  if (o.sweep.views.size() != 2) throw UsageError("--views: trade measures exactly two views");
  return o;
}

// The fixed sky grid: a viewer 10 m above the ground, views from the zenith to
// just above the horizon, suns from high to low, azimuths from toward the sun
// to away from it (SkyView queries: altitude m, view zenith, sun zenith, azimuth).
std::vector<glm::vec4> sky_grid() {
  std::vector<glm::vec4> q;
  for (float view_zenith : {0.0f, 20.0f, 40.0f, 60.0f, 75.0f, 85.0f, 89.0f})
    for (float sun_zenith : {20.0f, 45.0f, 70.0f, 85.0f})
      for (float azimuth : {0.0f, 45.0f, 90.0f, 135.0f, 180.0f}) q.emplace_back(10.0f, view_zenith, sun_zenith, azimuth);
  return q;
}

struct Case {
  std::string preset, size, format, orders, sky_path;
  atmo::LutSettings settings;
  bool finest = false;
};

struct Measured {
  PrecomputeTiming precompute;
  std::vector<float> luminance;          // per sky query
  double lighting_ms = 0.0;              // median "lighting" pass over both views
  std::vector<std::vector<float>> images;  // linear HDR per view
};

int size_rank(const std::string& s) { return s == "half" ? 0 : s == "default" ? 1 : 2; }

}  // namespace

std::string trade_usage() {
  return "usage: skyglass-bench trade [options]   (default 640x360, village overview + street_north,\n"
         "                                        sizes half,default x orders 1,2,4 x fp16,fp32)\n" +
         LutMatrix::usage() +
         "  --scene NAME          the scene of the two views (default village)\n"
         "  --views A,B           its two views (default overview,street_north)\n"
         "  --width W --height H  image size (default 640x360)\n"
         "  --sky-paths LIST      per-frame sky paths\n"
         "  --scene-dir DIR       the generated scene files\n"
         "  --pass-frames N       frames per view for the lighting pass median (default 3)\n"
         "  --csv FILE            also write the table as CSV\n"
         "The finest setting (largest size, most orders, fp32) is the reference; it is added when the grid lacks it.\n";
}

int run_trade(const std::vector<std::string>& args) {
  if (print_usage_if_asked(args, trade_usage())) return 0;
  const Options o = parse(args);
  const SceneSweep& sw = o.sweep;
  const LutMatrix& m = o.matrix;
  const std::vector<SweepScene> scenes = load_sweep_scenes(sw);
  const SweepScene& sc = scenes.front();
  if (sc.views.size() != 2) throw UsageError("--views: both views must be views of " + sc.name);

  // The finest setting first: every other case is measured against it.
  std::string finest_size = m.sizes.front(), finest_orders;
  for (const std::string& s : m.sizes)
    if (size_rank(s) > size_rank(finest_size)) finest_size = s;
  uint32_t most = 0;
  for (const std::string& ord : m.orders)
    if (ord != "adaptive" && ord != "preset" && to_uint("--orders", ord) > most) most = to_uint("--orders", ord);
  finest_orders = most > 0 ? std::to_string(most) : m.orders.front();
  std::vector<Case> cases;
  // One reference for the whole table: the finest tables on the first sky path
  // (full). The fast path's rows, its finest tables included, are errors against it.
  // The reference is the first preset's finest tables; every preset's grid is set against it.
  const std::string& reference_preset = m.presets.front();
  for (const std::string& sky_path : sw.sky_paths) {
    cases.push_back({reference_preset, finest_size, "fp32", finest_orders, sky_path,
                     lut_settings_for(m, reference_preset, finest_size, "fp32", finest_orders),
                     sky_path == sw.sky_paths.front()});
    for (const std::string& preset : m.presets)
      for (const std::string& size : m.sizes)
        for (const std::string& format : m.formats)
          for (const std::string& orders : m.orders) {
            if (preset == reference_preset && size == finest_size && format == "fp32" && orders == finest_orders)
              continue;
            cases.push_back({preset, size, format, orders, sky_path,
                             lut_settings_for(m, preset, size, format, orders), false});
          }
  }

  core::Context ctx(quiet_context_options());
  print_header("trade", ctx,
               {"resolution: " + std::to_string(sw.width) + "x" + std::to_string(sw.height),
                "scene: " + sc.name + ", views " + sc.views[0] + " and " + sc.views[1],
                "scene draws: opaque only (BLEND draws dropped)",
                "reference: the finest setting (preset " + reference_preset + ", " + finest_size + ", fp32, orders " +
                    finest_orders + ")",
                "method: precompute = sum of the LUT steps, each submitted on its own on a fresh executor; lighting = "
                "median wall clock of the 'lighting' pass over " + std::to_string(o.pass_frames) +
                " frames per view (one submit per pass); sky error = |L - L_ref| / L_ref of sky luminance on a "
                "140-direction grid (10 m, view zenith 0-89 deg, sun zenith 20-85 deg, azimuth 0-180 deg); "
                "image RMSE of linear HDR divided by the reference image's RMS"});
  const auto start = std::chrono::steady_clock::now();
  warm_up_precompute(ctx);

  const std::vector<glm::vec4> grid = sky_grid();
  passes::atmosphere::SkyQueryNode query(ctx);
  // The frames go through the public Engine (its own device); the table steps
  // above run on `ctx`. Opaque draws only: the table measures the atmosphere's
  // knobs, not the transparency technique.
  const EngineOptions base = scene_engine_options(sw.width, sw.height, true);
  Engine engine(base);
  engine.load_scene(sc.path, LoadOptions{.opaque_only = true});
  // The scene file's atmosphere (overrides, visibility), as the Engine lights it.
  const atmo::AtmosphereParameters atmosphere = api::inputs_of(FrameRequest{}, base, &sc.file).atmosphere;

  ResultTable table({"size", "scattering", "format", "orders", "orders_used", "sky_path", "precompute_ms",
                     "lighting_ms", "lut_mib", "sky_rel_err_mean", "sky_rel_err_max", "rmse_rel_" + sc.views[0],
                     "rmse_rel_" + sc.views[1], "preset"},
                    sw.csv);
  Measured reference;
  for (const Case& c : cases) {
    Measured me;
    me.precompute = time_precompute(ctx, atmosphere, c.settings, &query, grid);
    for (size_t i = 0; i < grid.size(); ++i)
      me.luminance.push_back(me.precompute.results[passes::atmosphere::SkyQueryNode::k_vec4_per_result * i].w);
    std::vector<double> lighting;
    EngineOptions options = with_variant(base, sw.techniques.front(), c.sky_path);
    options.atmosphere.luts = api::lut_options_of(c.settings);
    engine.set_options(options);
    for (const std::string& view_name : sc.views) {
      FrameRequest request = view_request(engine, view_name, Outputs{.linear_rgba32f = true});
      Frame f = engine.render(request);  // the Engine's own precompute of these tables, JIT
      request.time_each_pass = true;
      for (uint32_t k = 0; k < o.pass_frames; ++k) {
        f = engine.render(request);
        for (const PassTime& p : f.stats.passes)
          if (p.name == "lighting") lighting.push_back(p.wall_ms);
      }
      me.images.push_back(std::move(f.rgba32f));
    }
    me.lighting_ms = median(lighting);
    if (c.finest) reference = me;

    double err_sum = 0.0, err_max = 0.0;
    for (size_t i = 0; i < grid.size(); ++i) {
      const double ref = std::max(double(reference.luminance[i]), 1e-30);
      const double e = std::abs(double(me.luminance[i]) - double(reference.luminance[i])) / ref;
      err_sum += e;
      err_max = std::max(err_max, e);
    }
    std::vector<std::string> rmse;
    for (size_t v = 0; v < 2; ++v)
      rmse.push_back(cell("%.4g", rmse_rgb(me.images[v], reference.images[v]) /
                                      std::max(rms_rgb(reference.images[v]), 1e-30)));
    const atmo::ScatteringSize& z = c.settings.scattering;
    table.add({c.size + (c.finest ? " (reference)" : ""),
               std::to_string(z.r) + "x" + std::to_string(z.mu) + "x" + std::to_string(z.mu_s) + "x" +
                   std::to_string(z.nu),
               c.format, c.orders, std::to_string(me.precompute.orders_used), c.sky_path,
               cell("%.1f", me.precompute.total_ms), cell("%.2f", me.lighting_ms),
               cell("%.3f", mib(atmo::output_bytes(c.settings))), cell("%.4g", err_sum / double(grid.size())),
               cell("%.4g", err_max), rmse[0], rmse[1], c.preset});
  }
  table.finish();
  std::printf("elapsed: %.1f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return validation_exit_code(ctx);
}

}  // namespace skyglass::bench
