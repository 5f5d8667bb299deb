// skyglass-bench-transparency: the cost and the error of every transparency
// technique on a layer stack (N full-screen BLEND layers in front of the camera),
// measured in one process so the ratios compare like with like.
//
//   skyglass-bench-transparency [--width W --height H] [--layers N] [--alpha A]
//                               [--frames F] [--atmosphere on|off] [--lit] [--csv FILE]
//
// Per technique (inferred at lighting scales 1, 1/2 and 1/4): wall-clock frame time (median, min, max of F frames after
// two warm-up frames; a frame is Engine::render() to host memory), the median wall-clock time of each pass (a second
// run with one submit per pass), the technique's memory, and the error of the linear HDR image against the reference
// technique (RMSE and max absolute, relative to the reference's RMS).
// Prints a Markdown table; --csv also writes CSV. Not a test: it asserts nothing.
#include "engine/scene/gltf_export.hpp"
#include "engine/scene/layer_stack.hpp"
#include "skyglass/engine.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace skyglass;

struct Options {
  uint32_t width = 960, height = 540, layers = 8, frames = 10;
  float alpha = 0.5f;
  bool atmosphere = false, lit = false;
  std::string csv;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
      return argv[++i];
    };
    if (flag == "--width") o.width = uint32_t(std::stoul(value()));
    else if (flag == "--height") o.height = uint32_t(std::stoul(value()));
    else if (flag == "--layers") o.layers = uint32_t(std::stoul(value()));
    else if (flag == "--frames") o.frames = std::max(1u, uint32_t(std::stoul(value())));
    else if (flag == "--alpha") o.alpha = std::stof(value());
    else if (flag == "--atmosphere") o.atmosphere = value() == "on";
    else if (flag == "--lit") o.lit = true;
    else if (flag == "--csv") o.csv = value();
    else throw std::invalid_argument("unknown option " + flag);
  }
  if (o.width == 0 || o.height == 0 || o.layers == 0) throw std::invalid_argument("sizes must be > 0");
  return o;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

struct Result {
  std::string technique;
  double median_ms = 0, min_ms = 0, max_ms = 0;
  std::map<std::string, double> pass_ms;  // median per pass
  double memory_mib = 0;
  uint64_t fragments = 0, lost = 0, merged = 0;
  double rmse = 0, max_error = 0;  // relative to the reference's RMS
  std::vector<float> radiance;
};

Result run(Engine& engine, const FrameRequest& request, uint32_t frames) {
  const EngineOptions& options = engine.options();
  Result out;
  out.technique = transparency_name(options.transparency);
  if (options.transparency == Transparency::Inferred)
    out.technique += " 1/" + std::to_string(int(options.transparency_knobs.at("inferred-lighting-scale")));
  using clock = std::chrono::steady_clock;
  Frame f;
  for (int i = 0; i < 2; ++i) f = engine.render(request);  // JIT, allocation, pool sizing
  std::vector<double> times;
  for (uint32_t i = 0; i < frames; ++i) {
    const auto t0 = clock::now();
    f = engine.render(request);
    times.push_back(std::chrono::duration<double, std::milli>(clock::now() - t0).count());
  }
  out.median_ms = median(times);
  out.min_ms = *std::min_element(times.begin(), times.end());
  out.max_ms = *std::max_element(times.begin(), times.end());
  out.radiance = f.rgba32f;
  out.fragments = f.stats.transparent_fragments;
  out.lost = f.stats.transparent_fragments_lost;
  if (const auto merged = f.stats.transparency_figures.find("merged"); merged != f.stats.transparency_figures.end())
    out.merged = uint64_t(merged->second);
  out.memory_mib = double(f.stats.transparency_bytes) / (1024.0 * 1024.0);
  if (out.technique == "wboit") out.memory_mib = double(options.width) * options.height * (16 + 4) / (1024.0 * 1024.0);

  FrameRequest timed_request = request;
  timed_request.time_each_pass = true;
  std::map<std::string, std::vector<double>> passes;
  for (uint32_t i = 0; i < frames; ++i) {
    const Frame timed = engine.render(timed_request);
    for (const PassTime& p : timed.stats.passes) passes[p.name].push_back(p.wall_ms);
  }
  for (auto& [name, v] : passes) out.pass_ms[name] = median(v);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    // The layer stack reaches the Engine as a glTF file (write_untextured_gltf).
    std::vector<uint32_t> order(o.layers);
    std::iota(order.begin(), order.end(), 0u);
    std::shuffle(order.begin(), order.end(), std::mt19937(7));
    const std::filesystem::path stack =
        std::filesystem::temp_directory_path() / ("skyglass-layer-stack-" + std::to_string(::getpid()) + ".gltf");
    scene::write_untextured_gltf(scene::layer_stack(scene::test_layers(o.layers, o.alpha), order, o.lit), stack);
    EngineOptions options = EngineOptions::from_environment();
    options.width = o.width;
    options.height = o.height;
    options.atmosphere.enabled = o.atmosphere;
    options.atmosphere.fast_luts = false;
    Engine engine(options);
    engine.load_scene(stack);
    std::filesystem::remove(stack);
    // The camera the stacks are built for: the origin, looking down -Z, 60 degrees.
    FrameRequest request;
    request.pose = CameraPose{};
    request.pose.position = {0.0, 0.0, 0.0};
    request.vertical_fov_rad = 1.0471976;
    request.sun_direction = Vec3{0.4, 0.8, 0.45};  // lights the --lit layers
    request.exposure.mode = ExposureMode::Multiplier;

    std::vector<Result> results;
    for (Transparency t :
         {Transparency::Reference, Transparency::Forward, Transparency::Wboit, Transparency::LinkedList}) {
      options.transparency = t;
      engine.set_options(options);
      results.push_back(run(engine, request, o.frames));
    }
    // Inferred lighting at each lighting resolution (1, 1/2, 1/4 per axis).
    for (uint32_t scale : {1u, 2u, 4u}) {
      options.transparency = Transparency::Inferred;
      options.transparency_knobs["inferred-lighting-scale"] = scale;
      engine.set_options(options);
      results.push_back(run(engine, request, o.frames));
    }
    // Errors against the reference (the first run), relative to its RMS value.
    const std::vector<float>& ref = results.front().radiance;
    double ref_sq = 0.0;
    for (size_t i = 0; i < ref.size(); ++i)
      if (i % 4 != 3) ref_sq += double(ref[i]) * ref[i];
    const double ref_rms = std::sqrt(ref_sq / double(ref.size() / 4 * 3));
    for (Result& res : results) {
      double sq = 0.0, mx = 0.0;
      for (size_t i = 0; i < ref.size(); ++i) {
        if (i % 4 == 3) continue;
        const double d = double(res.radiance[i]) - ref[i];
        sq += d * d;
        mx = std::max(mx, std::abs(d));
      }
      res.rmse = std::sqrt(sq / double(ref.size() / 4 * 3)) / std::max(ref_rms, 1e-30);
      res.max_error = mx / std::max(ref_rms, 1e-30);
    }

    const DeviceInfo dev = engine.device();
    std::printf("# skyglass-bench-transparency\n\ndevice: %s | driver: %s | %ux%u | %u layers, alpha %.2f, %s, %s\n\n",
                dev.name.c_str(), dev.driver.c_str(), o.width, o.height, o.layers, o.alpha,
                o.atmosphere ? "atmosphere" : "plain lighting", o.lit ? "lit layers" : "unlit layers");
    std::printf("| technique | frame ms (median) | min | max | vs wboit | memory MiB | RMSE / RMS | max err / RMS | fragments | lost | merged | passes (median ms) |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    double wboit_ms = 0.0;
    for (const Result& res : results)
      if (res.technique == "wboit") wboit_ms = res.median_ms;
    std::ofstream csv;
    if (!o.csv.empty()) {
      csv.open(o.csv);
      csv << "technique,width,height,layers,frame_ms_median,frame_ms_min,frame_ms_max,memory_mib,rmse_rel,max_err_rel,"
             "fragments,lost,merged\n";
    }
    for (const Result& res : results) {
      std::string passes;
      for (const auto& [name, ms] : res.pass_ms) {
        if (name.find("transparency") == std::string::npos && name.find("list") == std::string::npos &&
            name.find("reference") == std::string::npos)
          continue;
        char buf[96];
        std::snprintf(buf, sizeof buf, "%s%s %.1f", passes.empty() ? "" : ", ", name.c_str(), ms);
        passes += buf;
      }
      std::printf("| %s | %.1f | %.1f | %.1f | %.2f | %.1f | %.3g | %.3g | %llu | %llu | %llu | %s |\n",
                  res.technique.c_str(), res.median_ms, res.min_ms, res.max_ms,
                  wboit_ms > 0 ? res.median_ms / wboit_ms : 0.0, res.memory_mib, res.rmse, res.max_error,
                  (unsigned long long)res.fragments, (unsigned long long)res.lost, (unsigned long long)res.merged,
                  passes.c_str());
      if (csv)
        csv << res.technique << ',' << o.width << ',' << o.height << ',' << o.layers << ',' << res.median_ms << ','
            << res.min_ms << ',' << res.max_ms << ',' << res.memory_mib << ',' << res.rmse << ',' << res.max_error
            << ',' << res.fragments << ',' << res.lost << ',' << res.merged << '\n';
    }
    std::printf("\nall passes of the linked-list frame (median ms):");
    for (const Result& res : results)
      if (res.technique == "linked-list")
        for (const auto& [name, ms] : res.pass_ms) std::printf(" %s %.1f;", name.c_str(), ms);
    std::printf("\n");
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "skyglass-bench-transparency: " << e.what() << "\n";
    return 1;
  }
}
