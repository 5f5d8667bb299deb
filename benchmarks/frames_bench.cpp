#include "benchmarks/frames_bench.hpp"

#include "benchmarks/bench_common.hpp"
#include "benchmarks/bench_scenes.hpp"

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

Timing time_view(Engine& engine, FrameRequest request, const Options& o) {
  using clock = std::chrono::steady_clock;
  for (uint32_t i = 0; i < o.warmup; ++i) (void)engine.render(request);  // JIT, allocation, LUTs, pool sizing
  std::vector<double> times;
  for (uint32_t i = 0; i < o.frames; ++i) {
    const auto t0 = clock::now();
    (void)engine.render(request);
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
  request.time_each_pass = true;
  std::map<std::string, std::vector<double>> passes;
  for (uint32_t i = 0; i < o.pass_frames; ++i) {
    const Frame f = engine.render(request);
    for (const PassTime& p : f.stats.passes) {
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
         "Frame time is the wall clock of Engine::render() until the frame (HDR, distance, LDR) is in host memory.\n";
}

int run_frames(const std::vector<std::string>& args) {
  if (print_usage_if_asked(args, frames_usage())) return 0;
  const Options o = parse(args);
  const SceneSweep& sw = o.sweep;
  const std::vector<SweepScene> scenes = load_sweep_scenes(sw);  // bad files fail before Vulkan starts

  Engine engine(scene_engine_options(sw.width, sw.height, o.atmosphere));
  print_header("frames", engine,
               {"resolution: " + std::to_string(sw.width) + "x" + std::to_string(sw.height),
                std::string("scenes: ") + (o.opaque_only ? "opaque draws only (BLEND draws dropped)" : "as generated"),
                "method: " + std::to_string(o.warmup) + " warm-up + " + std::to_string(o.frames) +
                    " timed frames per case (wall clock of Engine::render() until HDR, distance and LDR are in host "
                    "memory); pass medians of " +
                    std::to_string(o.pass_frames) + " frames with one submit per pass"});
  const auto start = std::chrono::steady_clock::now();

  ResultTable table({"scene", "view", "technique", "sky_path", "lighting", "width", "height", "frames", "avg_ms",
                     "min_ms", "max_ms", "avg_fps", "min_fps", "max_fps", "atmosphere_over_plain", "pass_median_ms"},
                    sw.csv);
  const Outputs outputs{.linear_rgba32f = true, .distance = true, .tonemapped_rgba8 = true};
  for (const SweepScene& sc : scenes) {
    if (sc.views.empty()) continue;
    engine.load_scene(sc.path, LoadOptions{.opaque_only = o.opaque_only});
    for (const std::string& view_name : sc.views) {
      const FrameRequest request = view_request(engine, view_name, outputs);
      // Without BLEND draws every technique renders the same frame: run one.
      const std::vector<std::string> techniques =
          o.opaque_only ? std::vector<std::string>{sw.techniques.front()} : sw.techniques;
      for (const std::string& technique : techniques) {
        // Plain lighting has no sky path: time it once per technique and set
        // each sky path's atmosphere row against it.
        const auto configure = [&](bool atmo, const std::string& sky_path) {
          engine.set_options(with_variant(scene_engine_options(sw.width, sw.height, atmo), technique, sky_path));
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
          configure(false, sw.sky_paths.front());
          plain_timing = time_view(engine, request, o);
          add_row(plain_timing, "-", "plain", "-");
        }
        if (o.atmosphere)
          for (const std::string& sky_path : sw.sky_paths) {
            configure(true, sky_path);
            const Timing t = time_view(engine, request, o);
            add_row(t, sky_path, "atmosphere", o.plain ? cell("%.3f", t.avg_ms / plain_timing.avg_ms) : "-");
          }
      }
    }
  }
  table.finish();
  std::printf("elapsed: %.1f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return 0;  // with validation on, a message fails the frame (Error) and the run
}

}  // namespace skyglass::bench
