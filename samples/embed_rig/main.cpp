// skyglass_embed_rig: a stand-in camera-in-the-loop rig. It embeds the engine
// through the public API only (skyglass/engine.hpp), drives an ego camera down
// the `traffic` scene's lane with the time of day advancing, receives each frame
// in a render_async callback, and writes an EXR sequence (radiance + distance)
// and a CSV of per-frame timings.
//
//   skyglass-scenegen --out scenes
//   skyglass_embed_rig --scene scenes/traffic.json --frames 30 --out rig
//       [--width 640 --height 360] [--start 2024-06-21T06:00:00+02:00 --hours 12]
//       [--plain] [--transparency forward|wboit|linked-list|reference|inferred] [--no-exr]
//       [--lens pinhole|brown-conrady|fisheye] [--png]
#include "engine/io/exr.hpp"  // the sample's own EXR and PNG writers; the engine API has none
#include "engine/io/png.hpp"
#include "skyglass/engine.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <iostream>
#include <mutex>
#include <string>
#include <vector>

namespace {

struct Args {
  std::string scene, out;
  int frames = 30;
  uint32_t width = 640, height = 360;
  std::string start = "2024-06-21T06:00:00+02:00";
  double hours = 12.0;  // simulated time the whole run spans
  bool plain = false, exr = true, png = false;
  skyglass::LensModel lens = skyglass::LensModel::Pinhole;
  skyglass::Transparency transparency = skyglass::Transparency::LinkedList;
};

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "skyglass_embed_rig: " << why << "\n"
            << "usage: skyglass_embed_rig --scene traffic.json --out DIR [--frames N] [--width W --height H]\n"
               "       [--start ISO8601 --hours H] [--plain] [--transparency forward|wboit|linked-list|reference|inferred]\n"
               "       [--no-exr] [--lens pinhole|brown-conrady|fisheye] [--png]\n";
  std::exit(2);
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(k + " needs a value");
      return argv[++i];
    };
    try {
      if (k == "--scene")
        a.scene = value();
      else if (k == "--out")
        a.out = value();
      else if (k == "--frames")
        a.frames = std::stoi(value());
      else if (k == "--width")
        a.width = uint32_t(std::stoul(value()));
      else if (k == "--height")
        a.height = uint32_t(std::stoul(value()));
      else if (k == "--start")
        a.start = value();
      else if (k == "--hours")
        a.hours = std::stod(value());
      else if (k == "--plain")
        a.plain = true;
      else if (k == "--no-exr")
        a.exr = false;
      else if (k == "--png")
        a.png = true;
      else if (k == "--lens") {
        const std::string l = value();
        if (l == "pinhole")
          a.lens = skyglass::LensModel::Pinhole;
        else if (l == "brown-conrady")
          a.lens = skyglass::LensModel::BrownConrady;
        else if (l == "fisheye")
          a.lens = skyglass::LensModel::KannalaBrandt;
        else
          usage("unknown --lens " + l);
      } else if (k == "--transparency") {
        const std::string t = value();
        const std::optional<skyglass::Transparency> technique = skyglass::transparency_from_name(t);
        if (!technique) usage("unknown --transparency " + t);
        a.transparency = *technique;
      } else
        usage("unknown argument " + k);
    } catch (const std::logic_error&) {
      usage("bad value for " + k);
    }
  }
  if (a.scene.empty() || a.out.empty()) usage("--scene and --out are required");
  if (a.frames < 1) usage("--frames must be at least 1");
  return a;
}

// "2024-06-21T06:00:00+02:00" plus `minutes`, in the same zone. Only the
// hour/minute/second fields move; the rig's runs stay within one day.
std::string advance(const std::string& iso, double minutes) {
  int y, mo, d, h, mi, s;
  char zone[16] = "";
  if (std::sscanf(iso.c_str(), "%d-%d-%dT%d:%d:%d%15s", &y, &mo, &d, &h, &mi, &s, zone) < 6)
    throw skyglass::Error(skyglass::ErrorCode::InvalidRequest, "--start must look like 2024-06-21T06:00:00+02:00");
  const long total = std::lround(((h * 60.0 + mi) * 60.0 + s) + minutes * 60.0);
  const long day = std::min(std::max(total, 0L), 86399L);
  char out[64];
  std::snprintf(out, sizeof out, "%04d-%02d-%02dT%02ld:%02ld:%02ld%s", y, mo, d, day / 3600, day / 60 % 60, day % 60,
                zone);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  try {
    std::filesystem::create_directories(args.out);
    skyglass::EngineOptions options = skyglass::EngineOptions::from_environment();
    options.width = args.width;
    options.height = args.height;
    options.atmosphere.enabled = !args.plain;
    options.transparency = args.transparency;
    options.verbose = true;
    skyglass::Engine engine(options);
    engine.load_scene(args.scene);

    std::ofstream csv(std::filesystem::path(args.out) / "timings.csv");
    csv << "frame,local_time,camera_z_m,render_ms,gpu_frame_ms,exr_ms,precompute_ran,transparent_fragments,"
           "device_mib\n";
    std::mutex csv_mutex;
    int failures = 0;

    // The ego camera drives down lane x = -1.5 m from z = -200 m at 20 m/s
    // with a slight weave, 10 frames a second; the time of day advances so the
    // run spans --hours.
    for (int i = 0; i < args.frames; ++i) {
      const double t = i / 10.0;
      const double z = -200.0 + 20.0 * t;
      const double x = -1.5 + 0.3 * std::sin(t * 0.7);
      skyglass::FrameRequest r;
      r.pose = skyglass::CameraPose::look_at({x, 1.25, z}, {x, 1.15, z + 50.0});
      r.vertical_fov_rad = 60.0 * 3.14159265358979 / 180.0;
      if (args.lens != skyglass::LensModel::Pinhole) {
        // A front camera's calibration: 100 degrees across for the barrel lens,
        // about 150 for the fisheye, principal point slightly off centre.
        const double f = args.lens == skyglass::LensModel::KannalaBrandt ? args.width / 2.6 : args.width / 2.4;
        r.intrinsics = skyglass::Intrinsics{f, f, args.width * 0.5 + 1.5, args.height * 0.5 - 2.0};
        r.distortion =
            args.lens == skyglass::LensModel::KannalaBrandt
                ? skyglass::Distortion{skyglass::LensModel::KannalaBrandt, 0.02, -0.005, 0.0, 0.0}
                : skyglass::Distortion{skyglass::LensModel::BrownConrady, -0.3, 0.09, 0.0, 0.0, 0.001, -0.001};
      }
      const double minutes = args.frames > 1 ? args.hours * 60.0 * i / (args.frames - 1) : 0.0;
      const std::string local = advance(args.start, minutes);
      r.solar_time = skyglass::SolarTime{local, 48.14, 11.58};
      r.outputs.distance = true;
      r.outputs.tonemapped_rgba8 = args.png;
      engine.render_async(r, [&, i, z, local](skyglass::FrameResult&& result) {
        if (!result.ok()) {
          std::cerr << "skyglass_embed_rig: frame " << i << ": " << result.error->what() << "\n";
          std::lock_guard lock(csv_mutex);
          ++failures;
          return;
        }
        const skyglass::Frame& f = result.frame;
        const auto start = std::chrono::steady_clock::now();
        if (args.exr) {
          char name[32];
          std::snprintf(name, sizeof name, "frame_%04d.exr", i);
          skyglass::io::write_exr(std::filesystem::path(args.out) / name, f.width, f.height, f.rgba32f, f.distance_m,
                                  {{"skyglassRadianceUnits", f.radiance_units}, {"skyglassLocalTime", local}});
        }
        if (args.png) {
          char name[32];
          std::snprintf(name, sizeof name, "frame_%04d.png", i);
          skyglass::io::write_png(std::filesystem::path(args.out) / name, f.width, f.height, f.rgba8);
        }
        const double exr_ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        std::lock_guard lock(csv_mutex);
        csv << i << "," << local << "," << z << "," << f.stats.total_ms << "," << f.stats.frame_ms << "," << exr_ms
            << "," << (f.stats.precompute_ran ? 1 : 0) << "," << f.stats.transparent_fragments << ","
            << double(f.stats.device_bytes_used) / (1024.0 * 1024.0) << "\n";
        std::cerr << "frame " << i << " " << local << ": " << f.stats.total_ms << " ms"
                  << (f.stats.precompute_ran ? " (atmosphere precompute)" : "") << "\n";
      });
    }
    engine.wait_idle();
    csv.close();
    if (!csv) throw std::runtime_error("cannot write " + args.out + "/timings.csv");
    if (failures) return 1;
    std::cerr << "skyglass_embed_rig: wrote " << args.frames << " frame(s) and timings.csv to " << args.out << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "skyglass_embed_rig: " << e.what() << "\n";
    return 1;
  }
}
