#include "benchmarks/frames_bench.hpp"

#include "benchmarks/bench_common.hpp"
#include "benchmarks/bench_scenes.hpp"
#include "engine/core/context.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>

namespace skyglass::bench {
namespace {

struct Options {
  SceneSweep sweep;
  uint32_t frames = 10, warmup = 2, pass_frames = 3;
  // --lighting: plain deferred and/or atmospheric lighting rows.
  bool plain = true, atmosphere = true;
  bool opaque_only = false;
};

Options parse(const std::vector<std::string>& args) {
  Options o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(flag + " needs a value");
      return args[++i];
    };
    if (o.sweep.parse_flag(flag, value)) continue;
    if (flag == "--frames") o.frames = to_uint(flag, value());
    else if (flag == "--warmup") o.warmup = to_uint(flag, value());
    else if (flag == "--pass-frames") o.pass_frames = to_uint(flag, value());
    else if (flag == "--lighting") {
      const std::vector<std::string> lighting = split(value());
      check_values("--lighting", lighting, {"plain", "atmosphere"}, false);
      o.plain = std::count(lighting.begin(), lighting.end(), "plain") > 0;
      o.atmosphere = std::count(lighting.begin(), lighting.end(), "atmosphere") > 0;
    }
    else if (flag == "--opaque-only") o.opaque_only = true;
    else throw UsageError("unknown option '" + flag + "'");
  }
  o.sweep.check();
  return o;
}

struct Timing {
  double avg_ms = 0, min_ms = 0, max_ms = 0;
  std::map<std::string, double> pass_ms;  // median per pass name
  std::vector<std::string> pass_order;    // first seen order
};

Timing time_view(renderer::Renderer& r, const scene::ViewSetup& view, renderer::FrameSettings s, const Options& o) {
  using clock = std::chrono::steady_clock;
  for (uint32_t i = 0; i < o.warmup; ++i) (void)r.render(view, s);  // JIT, allocation, LUTs, pool sizing
  std::vector<double> times;
  for (uint32_t i = 0; i < o.frames; ++i) {
    const auto t0 = clock::now();
    (void)r.render(view, s);
    times.push_back(std::chrono::duration<double, std::milli>(clock::now() - t0).count());
  }
  Timing t;
  double sum = 0.0;
  for (double v : times) sum += v;
  t.avg_ms = sum / double(times.size());
  t.min_ms = *std::min_element(times.begin(), times.end());
  t.max_ms = *std::max_element(times.begin(), times.end());
  // Per-pass times need one submit per pass, which changes the frame time:
  // they come from separate frames.
  s.time_each_pass = true;
  std::map<std::string, std::vector<double>> passes;
  for (uint32_t i = 0; i < o.pass_frames; ++i) {
    const renderer::Frame f = r.render(view, s);
    for (const rg::PassTiming& p : f.stats.passes) {
      if (!passes.count(p.name)) t.pass_order.push_back(p.name);
      passes[p.name].push_back(p.wall_ms);
    }
  }
  for (auto& [name, v] : passes) t.pass_ms[name] = median(v);
  return t;
}

std::string pass_cell(const Timing& t) {
  std::string out;
  for (const std::string& name : t.pass_order)
    out += (out.empty() ? "" : "; ") + name + " " + cell("%.2f", t.pass_ms.at(name));
  return out.empty() ? "-" : out;
}

}  // namespace

std::string frames_usage() {
  return "usage: skyglass-bench frames [options]\n" + SceneSweep::usage() +
         "  --frames N            timed frames per case (default 10)\n"
         "  --warmup N            untimed frames first (default 2)\n"
         "  --pass-frames N       frames with one submit per pass, for the pass medians (default 3)\n"
         "  --lighting LIST       plain,atmosphere (default both; the overhead column needs both)\n"
         "  --opaque-only         drop the scenes' BLEND draws (no transparency pass; technique column 'none')\n"
         "Frame time is the wall clock of render() until the frame (HDR, depth, LDR) is in host memory.\n";
}

int run_frames(const std::vector<std::string>& args) {
  if (print_usage_if_asked(args, frames_usage())) return 0;
  const Options o = parse(args);
  const SceneSweep& sw = o.sweep;
  const std::vector<SweepScene> scenes = load_sweep_scenes(sw);  // bad files fail before Vulkan starts

  core::Context ctx(quiet_context_options());
  print_header("frames", ctx,
               {"resolution: " + std::to_string(sw.width) + "x" + std::to_string(sw.height),
                std::string("scenes: ") + (o.opaque_only ? "opaque draws only (BLEND draws dropped)" : "as generated"),
                "method: " + std::to_string(o.warmup) + " warm-up + " + std::to_string(o.frames) +
                    " timed frames per case (wall clock of render() to host memory); pass medians of " +
                    std::to_string(o.pass_frames) + " frames with one submit per pass"});
  const auto start = std::chrono::steady_clock::now();

  ResultTable table({"scene", "view", "technique", "sky_path", "lighting", "width", "height", "frames", "avg_ms",
                     "min_ms", "max_ms", "avg_fps", "min_fps", "max_fps", "atmosphere_over_plain", "pass_median_ms"},
                    sw.csv);
  renderer::Renderer r(ctx);
  r.set_lut_cache(passes::atmosphere::lut_cache_options());  // SKYGLASS_LUT_CACHE, docs/lut-cache.md
  for (const SweepScene& sc : scenes) {
    if (sc.views.empty()) continue;
    r.load_scene(o.opaque_only ? without_blend_draws(sc.file.scene) : sc.file.scene);
    for (const std::string& view_name : sc.views) {
      const scene::ViewSetup view = view_of(sc.file, view_name, sw.width, sw.height);
      // Without BLEND draws every technique renders the same frame: run one.
      const std::vector<std::string> techniques =
          o.opaque_only ? std::vector<std::string>{sw.techniques.front()} : sw.techniques;
      for (const std::string& technique : techniques) {
        // Plain lighting has no sky path: time it once per technique and set
        // each sky path's atmosphere row against it.
        const auto settings = [&](bool atmo, const std::string& sky_path) {
          return with_variant(scene_settings(sc.file, sw.width, sw.height, atmo), technique, sky_path);
        };
        const auto add_row = [&](const Timing& t, const std::string& sky_path, const std::string& lighting,
                                 const std::string& ratio) {
          table.add({sc.name, view_name, o.opaque_only ? "none" : technique, sky_path, lighting,
                     std::to_string(sw.width), std::to_string(sw.height), std::to_string(o.frames),
                     cell("%.2f", t.avg_ms), cell("%.2f", t.min_ms), cell("%.2f", t.max_ms),
                     cell("%.3f", 1000.0 / t.avg_ms), cell("%.3f", 1000.0 / t.max_ms), cell("%.3f", 1000.0 / t.min_ms),
                     ratio, pass_cell(t)});
        };
        Timing plain_timing;
        if (o.plain) {
          plain_timing = time_view(r, view, settings(false, sw.sky_paths.front()), o);
          add_row(plain_timing, "-", "plain", "-");
        }
        if (o.atmosphere)
          for (const std::string& sky_path : sw.sky_paths) {
            const Timing t = time_view(r, view, settings(true, sky_path), o);
            add_row(t, sky_path, "atmosphere", o.plain ? cell("%.3f", t.avg_ms / plain_timing.avg_ms) : "-");
          }
      }
    }
  }
  table.finish();
  std::printf("elapsed: %.1f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return validation_exit_code(ctx);
}

}  // namespace skyglass::bench
