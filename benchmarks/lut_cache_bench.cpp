#include "benchmarks/lut_cache_bench.hpp"

#include "benchmarks/bench_common.hpp"
#include "engine/core/context.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace skyglass::bench {
namespace {

struct Options {
  std::string skyglass = std::string(SKYGLASS_BINARY_DIR) + "/skyglass";
  std::string scene = std::string(SKYGLASS_SOURCE_DIR) + "/assets/gltf/Box/glTF-Binary/Box.glb";
  uint32_t width = 320, height = 180, runs = 3;
  std::string render_args;  ///< appended to every render (LUT knobs, ...)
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
    if (flag == "--skyglass")
      o.skyglass = value();
    else if (flag == "--scene")
      o.scene = value();
    else if (flag == "--width")
      o.width = to_uint(flag, value());
    else if (flag == "--height")
      o.height = to_uint(flag, value());
    else if (flag == "--runs")
      o.runs = to_uint(flag, value());
    else if (flag == "--render-args")
      o.render_args = value();
    else if (flag == "--csv")
      o.csv = value();
    else
      throw UsageError("unknown option '" + flag + "'");
  }
  if (!std::filesystem::is_regular_file(o.skyglass))
    throw UsageError("--skyglass " + o.skyglass + ": no such executable (give the path of build/skyglass)");
  return o;
}

// Wall clock of one whole `skyglass render` process, in seconds; throws when it fails.
double time_render(const Options& o, const std::string& cache, const std::filesystem::path& dir) {
  const std::filesystem::path log = dir / "render.log";
  const std::string cmd = o.skyglass + " render --scene '" + o.scene + "' --width " + std::to_string(o.width) +
                          " --height " + std::to_string(o.height) + " --out '" + (dir / "out.exr").string() +
                          "' --lut-cache '" + cache + "' " + o.render_args + " > '" + log.string() + "' 2>&1";
  const auto start = std::chrono::steady_clock::now();
  const int status = std::system(cmd.c_str());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("render failed (" + cmd + "); its output is in " + log.string());
  return seconds;
}

}  // namespace

std::string lut_cache_usage() {
  return "usage: skyglass-bench lut-cache [--runs N] [--width W --height H] [--scene PATH]\n"
         "                                [--render-args \"ARGS\"] [--skyglass PATH] [--csv FILE]\n"
         "  whole-process wall clock of `skyglass render` with an empty LUT cache (cold), with its tables\n"
         "  on disk (warm), and with --atmosphere off for scale; N runs of each (default 3), their median\n";
}

int run_lut_cache(const std::vector<std::string>& args) {
  if (print_usage_if_asked(args, lut_cache_usage())) return 0;
  const Options o = parse(args);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("skyglass-bench-lut-cache-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  {
    core::Context ctx(quiet_context_options());
    print_header("lut-cache", ctx,
                 {"command: " + o.skyglass + " render --scene " + o.scene + " --width " + std::to_string(o.width) +
                      " --height " + std::to_string(o.height) + " --out OUT.exr --lut-cache DIR " + o.render_args,
                  "resolution: " + std::to_string(o.width) + "x" + std::to_string(o.height)});
  }
  ResultTable table({"case", "run", "wall_s"}, o.csv);
  std::vector<double> cold, warm, plain;
  for (uint32_t r = 0; r < o.runs; ++r) {
    const std::string cache = (dir / ("cache" + std::to_string(r))).string();
    cold.push_back(time_render(o, cache, dir));
    table.add({"cold", std::to_string(r), cell("%.3f", cold.back())});
  }
  const std::string last = (dir / ("cache" + std::to_string(o.runs - 1))).string();
  for (uint32_t r = 0; r < o.runs; ++r) {
    warm.push_back(time_render(o, last, dir));
    table.add({"warm", std::to_string(r), cell("%.3f", warm.back())});
  }
  Options no_atmosphere = o;
  no_atmosphere.render_args += " --atmosphere off";
  for (uint32_t r = 0; r < o.runs; ++r) {
    plain.push_back(time_render(no_atmosphere, "off", dir));
    table.add({"atmosphere_off", std::to_string(r), cell("%.3f", plain.back())});
  }
  table.add({"cold", "median", cell("%.3f", median(cold))});
  table.add({"warm", "median", cell("%.3f", median(warm))});
  table.add({"atmosphere_off", "median", cell("%.3f", median(plain))});
  table.finish();
  std::filesystem::remove_all(dir);
  return 0;
}

}  // namespace skyglass::bench
