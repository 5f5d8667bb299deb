#include "benchmarks/quality_bench.hpp"

#include "benchmarks/bench_common.hpp"
#include "benchmarks/bench_scenes.hpp"
#include "benchmarks/image_metrics.hpp"
#include "engine/io/png.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace skyglass::bench {
namespace {

struct Options {
  SceneSweep sweep;
  // Plain by default: the techniques differ in how they composite, not in how
  // they shade (every technique shares transparent_surface.glsl).
  std::string lighting = "plain";
  std::filesystem::path out_dir = "bench-quality";
  double diff_gain = 4.0;
  uint32_t warmup = 1;
};

Options parse(const std::vector<std::string>& args) {
  Options o;
  o.sweep.width = 640, o.sweep.height = 360;
  // The reference is the baseline of every row, not a row of its own.
  o.sweep.techniques.erase(std::remove(o.sweep.techniques.begin(), o.sweep.techniques.end(), "reference"),
                           o.sweep.techniques.end());
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(flag + " needs a value");
      return args[++i];
    };
    if (o.sweep.parse_flag(flag, value)) continue;
    if (flag == "--lighting") o.lighting = value();
    else if (flag == "--out-dir") o.out_dir = value();
    else if (flag == "--diff-gain") o.diff_gain = to_positive(flag, value());
    else if (flag == "--warmup") o.warmup = to_uint(flag, value());
    else throw UsageError("unknown option '" + flag + "'");
  }
  o.sweep.check();
  check_values("--lighting", {o.lighting}, {"plain", "atmosphere"}, false);
  if (o.sweep.width < 11 || o.sweep.height < 11) throw UsageError("--width/--height: at least 11 (the SSIM window)");
  return o;
}

Frame render(Engine& engine, const FrameRequest& request, uint32_t warmup) {
  for (uint32_t i = 0; i < warmup; ++i) (void)engine.render(request);
  return engine.render(request);
}

// The full sky path keeps the plain names; another path's images get its name
// too, so a run over both paths does not overwrite the full path's images.
std::string file_stem(const std::string& scene, const std::string& view, const std::string& sky_path,
                      const std::string& what) {
  return scene + "-" + view + (sky_path == "full" ? "" : "-" + sky_path) + "-" + what;
}

}  // namespace

std::string quality_usage() {
  return "usage: skyglass-bench quality [options]   (default 640x360, every technique but the reference)\n" +
         SceneSweep::usage() +
         "  --lighting L          plain (default) or atmosphere\n"
         "  --out-dir DIR         PNGs: SCENE-VIEW-reference.png, SCENE-VIEW-TECH.png, SCENE-VIEW-TECH-diff.png\n"
         "                        (SCENE-VIEW-fast-... on the fast sky path; default bench-quality)\n"
         "  --diff-gain G         difference images show |technique - reference| x G in 8-bit (default 4)\n"
         "  --warmup N            frames rendered before the measured one (default 1)\n"
         "PSNR is infinite when the tonemapped images are identical. HDR errors leave out the pixels where\n"
         "either image is not finite (inf / NaN); nonfinite_px counts them.\n";
}

int run_quality(const std::vector<std::string>& args) {
  if (print_usage_if_asked(args, quality_usage())) return 0;
  const Options o = parse(args);
  const SceneSweep& sw = o.sweep;
  const std::vector<SweepScene> scenes = load_sweep_scenes(sw);
  std::filesystem::create_directories(o.out_dir);

  Engine engine(scene_engine_options(sw.width, sw.height, o.lighting == "atmosphere"));
  print_header("quality", engine,
               {"resolution: " + std::to_string(sw.width) + "x" + std::to_string(sw.height), "lighting: " + o.lighting,
                "method: error against the reference technique of the same view; RMSE / max in linear HDR "
                "(rel: divided by the reference's RMS; non-finite pixels left out and counted); PSNR and SSIM (Wang et "
                "al. 2004, 11x11 Gaussian, "
                "mean over RGB) of the renderer's tonemapped 8-bit output",
                "images: " + o.out_dir.string() + " (difference x" + cell("%g", o.diff_gain) + ")"});
  const auto start = std::chrono::steady_clock::now();

  ResultTable table({"scene", "view", "technique", "sky_path", "lighting", "width", "height", "rmse", "rmse_rel",
                     "max_abs", "max_abs_rel", "psnr_db", "ssim", "nonfinite_px", "diff_png"},
                    sw.csv);
  const Outputs outputs{.linear_rgba32f = true, .tonemapped_rgba8 = true};
  for (const SweepScene& sc : scenes) {
    if (sc.views.empty()) continue;
    engine.load_scene(sc.path);
    for (const std::string& view_name : sc.views) {
      const FrameRequest request = view_request(engine, view_name, outputs);
      for (const std::string& sky_path : sw.sky_paths) {
        const EngineOptions base = scene_engine_options(sw.width, sw.height, o.lighting == "atmosphere");
        engine.set_options(with_variant(base, "reference", sky_path));
        const Frame ref = render(engine, request, o.warmup);
        io::write_png(o.out_dir / (file_stem(sc.name, view_name, sky_path, "reference") + ".png"), ref.width,
                      ref.height, ref.rgba8);
        const double ref_rms = std::max(rms_rgb(ref.rgba32f), 1e-30);
        for (const std::string& technique : sw.techniques) {
          engine.set_options(with_variant(base, technique, sky_path));
          const Frame f = render(engine, request, o.warmup);
          const std::string stem = file_stem(sc.name, view_name, sky_path, technique);
          io::write_png(o.out_dir / (stem + ".png"), f.width, f.height, f.rgba8);
          io::write_png(o.out_dir / (stem + "-diff.png"), f.width, f.height,
                        difference_rgb8(f.rgba8, ref.rgba8, o.diff_gain));
          const double rmse = rmse_rgb(f.rgba32f, ref.rgba32f), mx = max_abs_rgb(f.rgba32f, ref.rgba32f);
          const double psnr = psnr_rgb8(f.rgba8, ref.rgba8);
          table.add({sc.name, view_name, technique, sky_path, o.lighting, std::to_string(sw.width),
                     std::to_string(sw.height), cell("%.4g", rmse), cell("%.4g", rmse / ref_rms), cell("%.4g", mx),
                     cell("%.4g", mx / ref_rms), std::isinf(psnr) ? "inf" : cell("%.2f", psnr),
                     cell("%.5f", ssim_rgb8(f.width, f.height, f.rgba8, ref.rgba8)),
                     std::to_string(count_nonfinite_rgb(f.rgba32f, ref.rgba32f)), stem + "-diff.png"});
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
