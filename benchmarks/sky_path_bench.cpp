// skyglass-bench-sky-path: the full sky path (Bruneton tables per pixel) against
// the fast one (per-frame sky-view LUT + aerial-perspective froxels) on one
// scene view, in one process so the ratios compare like with like.
//
//   skyglass-bench-sky-path [--scene FILE.json|.glb] [--view NAME] [--sizes 1920x1080,640x360]
//                           [--frames F] [--sun-elevation DEG] [--sun-azimuth DEG] [--csv FILE]
//
// Per output size: the median wall-clock time of the lighting pass and of the
// transparency pass that shades fragments (one submit per pass, F frames after
// two warm-up frames) on each path; on the fast path with camera and sun still
// (its two table nodes are skipped) and with the sun nudged every frame (they
// rerun: their own median times); and the fast path's error against the full
// one: mean relative luminance error over background pixels and RMSE over all
// pixels / the full frame's mean, at the default table sizes and at half and
// twice them. Prints a Markdown table; --csv also writes CSV. Asserts nothing.
#include "skyglass/engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace skyglass;

struct Options {
  std::string scene = std::string(SKYGLASS_SOURCE_DIR) + "/assets/scenes/example.json";
  std::string view;
  std::vector<std::pair<uint32_t, uint32_t>> sizes{{1920, 1080}, {640, 360}};
  uint32_t frames = 5;
  double sun_elevation = 20.0, sun_azimuth = 200.0;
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
    if (flag == "--scene")
      o.scene = value();
    else if (flag == "--view")
      o.view = value();
    else if (flag == "--frames")
      o.frames = std::max(1u, uint32_t(std::stoul(value())));
    else if (flag == "--sun-elevation")
      o.sun_elevation = std::stod(value());
    else if (flag == "--sun-azimuth")
      o.sun_azimuth = std::stod(value());
    else if (flag == "--csv")
      o.csv = value();
    else if (flag == "--sizes") {
      o.sizes.clear();
      std::string list = value();
      size_t start = 0;
      while (start <= list.size()) {
        const size_t comma = std::min(list.find(',', start), list.size());
        const std::string item = list.substr(start, comma - start);
        const size_t x = item.find('x');
        if (x == std::string::npos) throw std::invalid_argument("--sizes expects WxH[,WxH...], got '" + list + "'");
        o.sizes.emplace_back(uint32_t(std::stoul(item.substr(0, x))), uint32_t(std::stoul(item.substr(x + 1))));
        start = comma + 1;
      }
    } else
      throw std::invalid_argument("unknown option " + flag);
  }
  for (const auto& [w, h] : o.sizes)
    if (w == 0 || h == 0) throw std::invalid_argument("sizes must be > 0");
  return o;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double luminance(const float* p) {
  return 0.0176 * p[0] + 0.9950 * p[1] + 0.0386 * p[2];
}

struct PathError {
  double background_rel = 0, nrmse = 0;
};

PathError compare(const Frame& full, const Frame& fast) {
  PathError e;
  double sq = 0, sum = 0, rel = 0;
  size_t background = 0;
  for (size_t i = 0; i < full.distance_m.size(); ++i) {
    const float* a = &full.rgba32f[i * 4];
    const float* b = &fast.rgba32f[i * 4];
    for (int c = 0; c < 3; ++c) {
      sq += double(b[c] - a[c]) * double(b[c] - a[c]);
      sum += a[c];
    }
    if (std::isinf(full.distance_m[i])) {
      rel += std::abs(luminance(b) - luminance(a)) / std::max(luminance(a), 1e-30);
      ++background;
    }
  }
  const double n = double(full.distance_m.size()) * 3.0;
  e.nrmse = std::sqrt(sq / n) / std::max(sum / n, 1e-30);
  e.background_rel = background ? rel / double(background) : 0.0;
  return e;
}

// Median per pass over `frames` timed frames (one submit per pass); with
// `vary_sun` the sun moves a little every frame, so per-frame tables rerun.
std::map<std::string, double> time_passes(Engine& engine, FrameRequest r, uint32_t frames, bool vary_sun, Frame* last) {
  r.time_each_pass = true;
  const Vec3 sun = *r.sun_direction;
  for (int i = 0; i < 2; ++i) *last = engine.render(r);  // JIT, allocation, LUT precompute
  std::map<std::string, std::vector<double>> passes;
  for (uint32_t i = 0; i < frames; ++i) {
    if (vary_sun) r.sun_direction = Vec3{sun[0] + 1e-4 * double(i + 1), sun[1], sun[2]};  // normalized by the Engine
    *last = engine.render(r);
    for (const PassTime& p : last->stats.passes) passes[p.name].push_back(p.wall_ms);
  }
  std::map<std::string, double> out;
  for (auto& [name, v] : passes) out[name] = median(v);
  return out;
}

double pass_or_zero(const std::map<std::string, double>& m, const std::string& name) {
  const auto it = m.find(name);
  return it == m.end() ? 0.0 : it->second;
}

// The transparency pass that shades fragments (aerial perspective per fragment).
double shading_pass(const std::map<std::string, double>& m) {
  for (const char* name : {"list.insert", "transparency.forward", "wboit.accumulate", "reference.insert"})
    if (m.count(name)) return m.at(name);
  return 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    EngineOptions options = EngineOptions::from_environment();
    options.atmosphere.enabled = true;
    options.atmosphere.fast_luts = false;  // the full tables: the error is the sky path's alone
    options.atmosphere.sun_disc = false;   // analytic on both paths; it would swamp the error statistics
    Engine engine(options);
    engine.load_scene(o.scene);
    // The named view, else the first the scene has (scene file, glTF camera, framing).
    SceneView view = engine.views().front();
    if (!o.view.empty()) {
      bool found = false;
      for (const SceneView& v : engine.views())
        if (v.name == o.view) view = v, found = true;
      if (!found) throw std::invalid_argument("--view '" + o.view + "': the scene has no such view");
    }
    const DeviceInfo dev = engine.device();
    std::printf("# skyglass-bench-sky-path\n\ndevice: %s | driver: %s | scene %s | sun %.1f deg, azimuth %.1f deg\n\n",
                dev.name.c_str(), dev.driver.c_str(), o.scene.c_str(), o.sun_elevation, o.sun_azimuth);
    std::printf(
        "| size | full lighting ms | fast lighting ms | ratio | full transparent ms | fast transparent ms | "
        "sky-view node ms | froxel node ms | bg rel. err x0.5 / x1 / x2 | NRMSE x0.5 / x1 / x2 |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    std::ofstream csv;
    if (!o.csv.empty()) {
      csv.open(o.csv);
      csv << "width,height,full_lighting_ms,fast_lighting_ms,full_transparent_ms,fast_transparent_ms,sky_view_ms,"
             "froxel_ms,bg_rel_half,bg_rel_default,bg_rel_double,nrmse_half,nrmse_default,nrmse_double\n";
    }
    std::string notes;  // the froxels' depth range per size
    for (const auto& [w, h] : o.sizes) {
      FrameRequest r;
      r.pose = view.pose;
      r.vertical_fov_rad = view.vertical_fov_rad;
      r.near_m = view.near_m;
      r.far_m = view.far_m;
      r.sun_direction = sun_direction(o.sun_elevation, o.sun_azimuth);
      r.exposure.mode = ExposureMode::Multiplier;  // the radiance compared is unexposed; no exposure pass timed
      r.outputs = Outputs{.linear_rgba32f = true, .distance = true};
      EngineOptions sized = options;
      sized.width = w;
      sized.height = h;
      sized.atmosphere.sky_path = SkyPath::Full;
      engine.set_options(sized);
      Frame full, fast, moving;
      const auto full_ms = time_passes(engine, r, o.frames, false, &full);
      sized.atmosphere.sky_path = SkyPath::Fast;
      engine.set_options(sized);
      const auto fast_ms = time_passes(engine, r, o.frames, false, &fast);
      const auto moving_ms = time_passes(engine, r, o.frames, true, &moving);
      PathError errors[3];
      const double factors[] = {0.5, 1.0, 2.0};
      for (int i = 0; i < 3; ++i) {
        const AtmosphereOptions defaults;
        const auto scale = [&](uint32_t n) { return std::max(2u, uint32_t(std::lround(n * factors[i]))); };
        EngineOptions tables = sized;
        tables.atmosphere.sky_view_width = scale(defaults.sky_view_width);
        tables.atmosphere.sky_view_height = scale(defaults.sky_view_height / 2) * 2;
        tables.atmosphere.froxels = {scale(defaults.froxels[0]), scale(defaults.froxels[1]),
                                     scale(defaults.froxels[2])};
        engine.set_options(tables);
        errors[i] = compare(full, engine.render(r));
      }
      const double fl = pass_or_zero(full_ms, "lighting"), fa = pass_or_zero(fast_ms, "lighting");
      const double sky = pass_or_zero(moving_ms, "fast_sky.sky_view");
      const double froxel = pass_or_zero(moving_ms, "fast_sky.aerial_perspective");
      std::printf(
          "| %ux%u | %.1f | %.1f | %.2f | %.1f | %.1f | %.1f | %.1f | %.2e / %.2e / %.2e | %.2e / %.2e / %.2e |\n", w,
          h, fl, fa, fa > 0 ? fl / fa : 0.0, shading_pass(full_ms), shading_pass(fast_ms), sky, froxel,
          errors[0].background_rel, errors[1].background_rel, errors[2].background_rel, errors[0].nrmse,
          errors[1].nrmse, errors[2].nrmse);
      char note[96];
      std::snprintf(note, sizeof note, "%s%ux%u %.1f m", notes.empty() ? "" : ", ", w, h, fast.stats.fast_sky_far_m);
      notes += note;
      std::fflush(stdout);
      if (csv)
        csv << w << ',' << h << ',' << fl << ',' << fa << ',' << shading_pass(full_ms) << ',' << shading_pass(fast_ms)
            << ',' << sky << ',' << froxel << ',' << errors[0].background_rel << ',' << errors[1].background_rel << ','
            << errors[2].background_rel << ',' << errors[0].nrmse << ',' << errors[1].nrmse << ',' << errors[2].nrmse
            << '\n';
    }
    std::printf(
        "\nfull lighting pass: per-pixel Bruneton tables; fast: sky-view LUT + froxels, its two table nodes "
        "skipped (camera and sun still); node columns: their times when the sun moves every frame.\n"
        "froxel depth range: %s\n",
        notes.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "skyglass-bench-sky-path: " << e.what() << "\n";
    return 1;
  }
}
